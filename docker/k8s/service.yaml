# One stable address for the replicas: http://motionstyle/ inside the cluster.
apiVersion: v1
kind: Service
metadata:
  name: motionstyle
  labels: {app: motionstyle}
spec:
  type: ClusterIP
  selector: {app: motionstyle}
  ports:
    - {name: http, port: 80, targetPort: http}
