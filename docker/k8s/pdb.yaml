# pdb.yaml - a node drain keeps at least one replica of hhosim serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: hhosim
  labels:
    app.kubernetes.io/name: hhosim
    app.kubernetes.io/component: api
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: hhosim
