# More replicas under CPU load (the solves are CPU-bound). Each new replica
# starts with empty caches; clients resend definitions on 404.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: milstol
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: milstol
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
    scaleDown:
      stabilizationWindowSeconds: 300
