# m3plan-server configuration of the integration tests (tests/integration): the shipped robots,
# two shipped scenes and the decoupled trap (a plan that runs until its time limit), tight limits.
listen: 127.0.0.1:0
preload:
  robots: [../../configs/robots/ur5_omni.yaml, ../../configs/robots/iiwa14_omni.yaml]
  problems: [../../configs/scenes/a.yaml, ../../configs/scenes/b.yaml, decoupled_trap.yaml]
workers:
  grpc_threads: 24
  plan_threads: 1
drain_grace_s: 5
log:
  level: info
  format: json
limits:
  max_planning_time_s: 60
  max_concurrent_plans: 4
  max_message_bytes: 8388608
  max_robots: 8
  max_threads_per_plan: 2
  max_octree_nodes: 1000000
  max_waypoints: 10000
