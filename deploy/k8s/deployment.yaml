# The MILSTOL server: stateless replicas (each keeps only an LRU cache of
# aircraft definitions and results), so any number can run behind the Service.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: milstol
  labels:
    app.kubernetes.io/name: milstol
    app.kubernetes.io/component: server
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: milstol
      app.kubernetes.io/component: server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: milstol
        app.kubernetes.io/component: server
    spec:
      # SIGTERM: the server stops accepting, finishes the requests in flight
      # (an idle keep-alive connection can hold it for up to
      # MILSTOL_KEEP_ALIVE_TIMEOUT_S) and exits 0.
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: milstol
              app.kubernetes.io/component: server
      containers:
        - name: milstol
          image: milstol:latest   # your registry's copy of docker/Dockerfile's image
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          env:
            - name: MILSTOL_HOST
              value: "0.0.0.0"
            - name: MILSTOL_PORT
              value: "8080"
            - name: MILSTOL_THREADS
              value: "64"
            - name: MILSTOL_MAX_IN_FLIGHT
              value: "512"
            - name: MILSTOL_MAX_BODY_BYTES
              value: "8388608"
            - name: MILSTOL_AIRCRAFT_CACHE_BYTES
              value: "67108864"
            - name: MILSTOL_RESULT_CACHE_BYTES
              value: "67108864"
            - name: MILSTOL_MAX_GRID_CASES
              value: "2000"
            - name: MILSTOL_COMPUTE_DEADLINE_MS
              value: "5000"
            - name: MILSTOL_KEEP_ALIVE_TIMEOUT_S
              value: "5"
            - name: MILSTOL_LOG_LEVEL
              value: info
          resources:
            # The two caches (64 MiB each) plus threads and buffers.
            requests:
              cpu: 250m
              memory: 192Mi
            limits:
              cpu: "2"
              memory: 512Mi
          startupProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 1
            failureThreshold: 30
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            preStop:
              # Lets the endpoints controller and kube-proxy drop the pod
              # before SIGTERM closes the listening socket.
              exec:
                command: ["busybox", "sleep", "5"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
