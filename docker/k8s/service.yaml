# service.yaml - one stable address in front of the hhosim pods (port 80 -> 8080).
apiVersion: v1
kind: Service
metadata:
  name: hhosim
  labels:
    app.kubernetes.io/name: hhosim
    app.kubernetes.io/component: api
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: hhosim
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
