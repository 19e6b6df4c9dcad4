# m3plan-server on Kubernetes (docs/deploy.md). Replicas are interchangeable: models are named
# by content hash; a replica that lacks one answers NOT_FOUND, and the CLI sends the models with the plan.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: m3plan
  labels: {app: m3plan}
spec:
  replicas: 3
  selector:
    matchLabels: {app: m3plan}
  template:
    metadata:
      labels: {app: m3plan}
    spec:
      # SIGTERM drains for drain_grace_s (20 s in the image's config); give it more before SIGKILL.
      terminationGracePeriodSeconds: 40
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
      containers:
        - name: m3plan
          image: m3plan:latest
          args: ["--config", "/opt/m3plan/share/m3plan/configs/server-docker.yaml"]
          ports:
            - {name: grpc, containerPort: 50051}
          # Native gRPC probes against grpc.health.v1: alive once serving; ready while serving
          # the planner (NOT_SERVING while draining takes the pod out of the Service at once).
          startupProbe:
            grpc: {port: 50051}
            periodSeconds: 2
            failureThreshold: 30
          livenessProbe:
            grpc: {port: 50051}
            periodSeconds: 10
            failureThreshold: 3
          readinessProbe:
            grpc: {port: 50051, service: m3plan.v1.Planner}
            periodSeconds: 5
            failureThreshold: 1
          # Sized from the soak (docs/benchmarks.md): 148 MiB at start, 462 MiB once the six
          # scenes' collision worlds are cached, 468 MiB at most over 10 minutes of 16 clients;
          # a plan uses one core (plan_threads: 1) and two may run at once (max_concurrent_plans).
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
