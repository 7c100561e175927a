openapi: 3.1.0
info:
  title: hhosim
  version: 0.1.0
paths: {}
