# motionstyle-server replicas. Each pod is sized for two cores: two inference workers with one
# intra-op thread each (docs/design.md §3.6). The replica count is the HorizontalPodAutoscaler's
# (hpa.yaml): a count here would reset it on every apply. The image is the one docker/check.sh
# builds, pushed to your registry: kustomization.yaml names it (README "Deployment").
apiVersion: apps/v1
kind: Deployment
metadata:
  name: motionstyle
  labels: {app: motionstyle}
spec:
  selector:
    matchLabels: {app: motionstyle}
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 0, maxSurge: 1}
  template:
    metadata:
      labels: {app: motionstyle}
    spec:
      # Longer than the preStop delay plus the longest request (MOTIONSTYLE_REQUEST_TIMEOUT_MS).
      terminationGracePeriodSeconds: 90
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: motionstyle
          image: motionstyle:0.1
          imagePullPolicy: IfNotPresent
          ports:
            - {name: http, containerPort: 8080}
          env:
            - {name: MOTIONSTYLE_WORKERS, value: "2"}
            - {name: MOTIONSTYLE_THREADS, value: "1"}
            - {name: MOTIONSTYLE_MAX_BATCH, value: "16"}
            - {name: MOTIONSTYLE_MAX_QUEUE, value: "64"}
            - {name: MOTIONSTYLE_REQUEST_TIMEOUT_MS, value: "60000"}
            # Request bodies held at once (MiB); past it, 503 with Retry-After. The memory limit is
            # this budget, plus the server under steady load (358 MB resident: library code,
            # models and batch buffers, the allocator's kept free memory; bench/RESULTS.md), plus
            # room for what handlers build from the bodies: 256 + 358 + ~400 within 1Gi.
            - {name: MOTIONSTYLE_MAX_INFLIGHT_MB, value: "256"}
            # Optional: kubectl create secret generic motionstyle-api-keys --from-literal=keys=KEY1,KEY2
            - name: MOTIONSTYLE_API_KEYS
              valueFrom:
                secretKeyRef: {name: motionstyle-api-keys, key: keys, optional: true}
          # Requested: the steady-load resident size with a margin; limited as said above.
          resources:
            requests: {cpu: "2", memory: 512Mi}
            limits: {cpu: "2", memory: 1Gi}
          # Loading and warming the model takes a few seconds; no liveness verdict before that.
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 30
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          # 503 until the models are warm, and again while draining: no traffic then.
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 1
          lifecycle:
            # Let the Service take the pod out of its endpoints before SIGTERM starts the drain.
            preStop:
              exec:
                command: ["sleep", "10"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
