# versor: one uvicorn worker per pod; scale with replicas (see hpa.yaml).
# Build and push the image first (see the README), then set `image:` to where you pushed it.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: versor
  labels:
    app.kubernetes.io/name: versor
    app.kubernetes.io/component: api
spec:
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: versor
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: versor
        app.kubernetes.io/component: api
    spec:
      automountServiceAccountToken: false
      # preStop (5 s) + VERSOR_SHUTDOWN_TIMEOUT (20 s) + margin.
      terminationGracePeriodSeconds: 30
      securityContext:
        # The image's user: uid and gid 10001, not root.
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
              app.kubernetes.io/name: versor
      containers:
        - name: versor
          image: versor:0.1.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8000
              protocol: TCP
          env:
            - name: VERSOR_WORKERS
              value: "1"
            - name: VERSOR_SHUTDOWN_TIMEOUT
              value: "20"
            - name: VERSOR_LOG_LEVEL
              value: info
            # One large request computing at a time (the pod has one CPU; the node's cores
            # would otherwise set it): its peak and the bodies waiting fit in the limit.
            - name: VERSOR_HEAVY_THREADS
              value: "1"
          resources:
            # Idle: about 70 MB. A request at the item limit (1 000 000 items) peaks at up to
            # 650 MB above that (README, "peak growth"; make attack holds every endpoint to it).
            requests:
              cpu: 500m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            runAsUser: 10001
            runAsGroup: 10001
            capabilities:
              drop: ["ALL"]
          startupProbe:
            httpGet:
              path: /ready
              port: http
            periodSeconds: 1
            failureThreshold: 30
          readinessProbe:
            httpGet:
              path: /ready
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            # Let the Service drop this pod from its endpoints before SIGTERM arrives;
            # then uvicorn stops accepting and finishes the requests in flight.
            preStop:
              exec:
                command: ["sleep", "5"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
