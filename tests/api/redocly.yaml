# Redocly CLI lint rules for api-spec/openapi.yaml (run by tests/suites/api.sh).
extends:
  - recommended
rules:
  operation-4xx-response: error
  no-invalid-media-type-examples: error
