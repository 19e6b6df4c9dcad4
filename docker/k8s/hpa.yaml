# Scale on CPU: planning is CPU-bound (one core per plan), so busy replicas are hot ones.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: m3plan
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: m3plan}
  minReplicas: 3
  maxReplicas: 12
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300   # plans are bursty: do not drop replicas at the first lull
