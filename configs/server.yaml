# m3plan-server's default configuration (docs/server.md). Paths are relative to this file.
listen: 127.0.0.1:50051          # loopback only; 0.0.0.0:50051 to serve a network
preload:                         # loaded at start-up; their IDs are content hashes
  robots: [robots/ur5_omni.yaml, robots/iiwa14_omni.yaml, robots/ur5_omni_mesh.yaml]
  problems: [scenes/a.yaml, scenes/b.yaml, scenes/c.yaml, scenes/d.yaml, scenes/e.yaml, scenes/f.yaml,
             scenes/c-mesh.yaml]
plugins:
  directories: []                # searched after the built-ins, before M3PLAN_PLUGIN_PATH
workers:
  grpc_threads: 16               # threads serving calls; ≥ max_concurrent_plans + max_resolve_streams + 2
  plan_threads: 0                # racing planner threads of a plan asking for 0; 0 = all cores
drain_grace_s: 10                # SIGTERM: in-flight calls may finish this long, then are cancelled [s]
log:
  level: info                    # trace, debug, info, warn, error, off
  format: text                   # text, or json (one JSON object per line)
limits:
  max_planning_time_s: 120       # largest time_limit_s of a plan [s]
  max_concurrent_plans: 2        # one more gets RESOURCE_EXHAUSTED at once
  max_concurrent_resolves: 64
  max_resolve_streams: 8         # open ResolveRedundancyStream calls (each holds a serving thread)
  max_message_bytes: 67108864    # 64 MiB, each way
  max_robots: 8                  # largest team
  max_waypoints: 200000          # largest plan returned
  max_octree_bytes: 268435456    # 256 MiB
  max_octree_nodes: 50000000     # read from the header before the tree is built
  max_threads_per_plan: 0        # 0 = the number of cores
  max_loaded_models: 512         # robots + environments + problems
  scene_cache_size: 16           # planning scenes (problem + metric) kept for plans and resolves
