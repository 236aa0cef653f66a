# Voluntary disruptions (node drains, upgrades) leave at least one pod serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: versor
  labels:
    app.kubernetes.io/name: versor
    app.kubernetes.io/component: api
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: versor
