# m3plan-server's configuration in the Docker image (installed as
# /opt/m3plan/share/m3plan/configs/server-docker.yaml; docs/deploy.md). Paths are relative to this
# file. Mount another file over it, or pass --config, to change it.
listen: 0.0.0.0:50051            # every interface of the container
preload:
  robots: [robots/ur5_omni.yaml, robots/iiwa14_omni.yaml, robots/ur5_omni_mesh.yaml]
  problems: [scenes/a.yaml, scenes/b.yaml, scenes/c.yaml, scenes/d.yaml, scenes/e.yaml, scenes/f.yaml,
             scenes/c-mesh.yaml]
workers:
  grpc_threads: 16
  plan_threads: 1                # one core per plan: replicas scale out, plans side by side
drain_grace_s: 20                # Kubernetes' terminationGracePeriodSeconds (docker/k8s) is longer
log:
  level: info
  format: json                   # one JSON object per line, for the log collector
limits:
  max_planning_time_s: 120
  max_concurrent_plans: 2
  max_concurrent_resolves: 64
  max_resolve_streams: 8
  max_message_bytes: 67108864
  max_robots: 8
  max_waypoints: 200000
  max_octree_bytes: 268435456
  max_octree_nodes: 50000000
  max_threads_per_plan: 1
  max_loaded_models: 512
  scene_cache_size: 16
