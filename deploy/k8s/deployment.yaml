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
      # SIGTERM: the server stops accepting, closes its idle connections,
      # finishes the requests in flight and exits 0; nginx drains the same way.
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
      # The server listens on the pod's loopback only; nginx (the front,
      # deploy/k8s/nginx-front.conf) takes the clients on 8080 and hands the
      # server whole requests (docs/deployment.md, "The nginx front").
      containers:
        - name: milstol
          image: milstol:latest   # your registry's copy of docker/Dockerfile's image
          imagePullPolicy: IfNotPresent
          env:
            - name: MILSTOL_HOST
              value: "127.0.0.1"
            - name: MILSTOL_PORT
              value: "8081"
            # Two quick workers and one grid worker per core of the limit below.
            - name: MILSTOL_THREADS
              value: "4"
            - name: MILSTOL_GRID_THREADS
              value: "2"
            - name: MILSTOL_MAX_IN_FLIGHT
              value: "512"
            - name: MILSTOL_MAX_BODY_BYTES
              value: "4194304"
            - name: MILSTOL_MAX_BODY_BYTES_IN_FLIGHT
              value: "16777216"
            - name: MILSTOL_MAX_CONNECTIONS
              value: "4096"
            - name: MILSTOL_HEADER_TIMEOUT_MS
              value: "10000"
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
            # The two caches (64 MiB each), 16 MiB of request bodies with
            # their parsed JSON, threads and buffers
            # (tests/integration/attacks_test.cpp holds 64 maximum-size
            # bodies at once under 512 MiB).
            requests:
              cpu: 250m
              memory: 192Mi
            limits:
              cpu: "2"
              memory: 512Mi
          # Probed on the loopback from inside the container.
          startupProbe:
            exec:
              command: ["busybox", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8081/healthz"]
            periodSeconds: 1
            failureThreshold: 30
          livenessProbe:
            exec:
              command: ["busybox", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8081/healthz"]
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
        - name: nginx
          image: nginx:1.22
          imagePullPolicy: IfNotPresent
          command: ["nginx", "-c", "/etc/nginx/milstol/nginx-front.conf", "-g", "daemon off;"]
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          volumeMounts:
            - name: nginx-front
              mountPath: /etc/nginx/milstol
              readOnly: true
            - name: nginx-tmp
              mountPath: /tmp
          resources:
            requests:
              cpu: 50m
              memory: 32Mi
            limits:
              cpu: "1"
              memory: 128Mi
          # Ready when the server answers through the front.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /nginx-health
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            preStop:
              # nginx stays until the server has finished (it gets SIGTERM with it).
              exec:
                command: ["sleep", "5"]
          securityContext:
            runAsUser: 101  # the image's nginx user
            runAsGroup: 101
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
      volumes:
        - name: nginx-front
          configMap:
            name: milstol-nginx-front
        - name: nginx-tmp
          emptyDir:
            medium: Memory
            sizeLimit: 64Mi
