# Envoy in front of the three replicas of docker/compose.yaml: HTTP/2 (gRPC) on 50051, round
# robin over the replicas that pass the gRPC health check, long plans allowed (no route timeout:
# the client's deadline bounds a call, and the server caps a plan's time).
admin:
  address:
    socket_address: {address: 0.0.0.0, port_value: 9901}
static_resources:
  listeners:
    - name: grpc
      address:
        socket_address: {address: 0.0.0.0, port_value: 50051}
      filter_chains:
        - filters:
            - name: envoy.filters.network.http_connection_manager
              typed_config:
                "@type": type.googleapis.com/envoy.extensions.filters.network.http_connection_manager.v3.HttpConnectionManager
                stat_prefix: m3plan
                codec_type: HTTP2
                stream_idle_timeout: 0s
                route_config:
                  name: m3plan
                  virtual_hosts:
                    - name: m3plan
                      domains: ["*"]
                      routes:
                        - match: {prefix: "/"}
                          route:
                            cluster: m3plan
                            timeout: 0s
                            retry_policy:
                              retry_on: unavailable
                              num_retries: 2
                http_filters:
                  - name: envoy.filters.http.router
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.router.v3.Router
  clusters:
    - name: m3plan
      type: STRICT_DNS
      lb_policy: ROUND_ROBIN
      connect_timeout: 1s
      typed_extension_protocol_options:
        envoy.extensions.upstreams.http.v3.HttpProtocolOptions:
          "@type": type.googleapis.com/envoy.extensions.upstreams.http.v3.HttpProtocolOptions
          explicit_http_config:
            http2_protocol_options:
              max_concurrent_streams: 100
      health_checks:
        - timeout: 3s
          interval: 5s
          unhealthy_threshold: 2
          healthy_threshold: 1
          grpc_health_check:
            service_name: m3plan.v1.Planner
      load_assignment:
        cluster_name: m3plan
        endpoints:
          - lb_endpoints:
              - endpoint: {address: {socket_address: {address: m3plan-1, port_value: 50051}}}
              - endpoint: {address: {socket_address: {address: m3plan-2, port_value: 50051}}}
              - endpoint: {address: {socket_address: {address: m3plan-3, port_value: 50051}}}
