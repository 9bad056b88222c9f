# kubectl apply -k docker/k8s
# The image: set newName to where you pushed it (README "Deployment"), for example
#   kustomize edit set image motionstyle=registry.example.com/motionstyle:0.1
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
images:
  - name: motionstyle
    newName: motionstyle
    newTag: "0.1"
