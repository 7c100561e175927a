# hpa.yaml - scale the Deployment on CPU: a simulation is CPU-bound and the daemon keeps no
# state, so CPU use per pod is the load. 70 % of the 1-CPU request leaves room for a burst
# while a new pod starts (in about a second).
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: hhosim
  labels:
    app.kubernetes.io/name: hhosim
    app.kubernetes.io/component: api
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: hhosim
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Pods
          value: 4
          periodSeconds: 15
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Percent
          value: 50
          periodSeconds: 60
