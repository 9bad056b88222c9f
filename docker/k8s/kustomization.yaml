# kubectl apply -k docker/k8s
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
