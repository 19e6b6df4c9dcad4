# Three m3plan-server replicas behind Envoy (docs/deploy.md):
#   docker build -f docker/Dockerfile -t m3plan:latest .
#   docker compose -f docker/compose.yaml up
# Clients call Envoy on localhost:50051; Envoy spreads calls round robin over the healthy
# replicas (gRPC health checks). Any replica serves any request: models are named by content, and
# a replica that lacks one answers NOT_FOUND naming it, and the CLI sends the models with the plan.
name: m3plan
services:
  m3plan-1: &replica
    image: m3plan:latest
    restart: unless-stopped
    stop_grace_period: 30s        # longer than drain_grace_s (20 s) in the image's config
    expose: ["50051"]
  m3plan-2: *replica
  m3plan-3: *replica
  envoy:
    image: envoyproxy/envoy:v1.28-latest
    command: ["envoy", "-c", "/etc/envoy/envoy.yaml"]
    volumes:
      - ./envoy.yaml:/etc/envoy/envoy.yaml:ro
    ports:
      - "50051:50051"             # gRPC, to the replicas
      - "127.0.0.1:9901:9901"     # Envoy's admin page, local only
    depends_on: [m3plan-1, m3plan-2, m3plan-3]
