# Keeps at least one replica through node drains and upgrades.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: milstol
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: milstol
      app.kubernetes.io/component: server
