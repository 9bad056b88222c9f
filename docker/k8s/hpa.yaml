# More replicas when the pods' CPU is busy. Inference is CPU-bound and batched, so CPU use
# follows load closely; 70% leaves room for a burst while a new pod loads (a few seconds).
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: motionstyle
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: motionstyle}
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
