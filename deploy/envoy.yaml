# Envoy in front of lightscope-server, for sites that terminate TLS and speak gRPC-Web at the edge
# instead of using the server's own HTTP port. Browsers reach https://HOST:8443/; Envoy's
# standard grpc_web filter turns gRPC-Web into gRPC for the server's gRPC port (HTTP/2,
# 127.0.0.1:50051), with CORS for the page's origin, and forwards every other path (the page,
# /metrics, /healthz) to the server's HTTP port (127.0.0.1:8080).
#
#   envoy -c deploy/envoy.yaml       # Envoy 1.2x; put your certificate and key at the paths below
#
# Streams stay latest-wins through Envoy: it buffers at most one flow-control window per stream
# (initial_stream_window_size below) before the server's writes wait, so a slow browser makes the
# server skip states, not queue them. The bearer token travels as the `authorization` header.
static_resources:
  listeners:
    - name: lightscope_https
      address:
        socket_address: { address: 0.0.0.0, port_value: 8443 }
      filter_chains:
        - transport_socket:
            name: envoy.transport_sockets.tls
            typed_config:
              "@type": type.googleapis.com/envoy.extensions.transport_sockets.tls.v3.DownstreamTlsContext
              common_tls_context:
                tls_certificates:
                  - certificate_chain: { filename: /etc/lightscope/tls/server.pem }
                    private_key: { filename: /etc/lightscope/tls/server.key }
          filters:
            - name: envoy.filters.network.http_connection_manager
              typed_config:
                "@type": type.googleapis.com/envoy.extensions.filters.network.http_connection_manager.v3.HttpConnectionManager
                stat_prefix: lightscope
                codec_type: AUTO
                stream_idle_timeout: 0s          # Watch streams may be quiet for a long time
                request_headers_timeout: 10s     # slow-loris guard
                common_http_protocol_options:
                  headers_with_underscores_action: REJECT_REQUEST
                route_config:
                  name: lightscope
                  virtual_hosts:
                    - name: lightscope
                      domains: ["*"]
                      typed_per_filter_config:
                        envoy.filters.http.cors:
                          "@type": type.googleapis.com/envoy.extensions.filters.http.cors.v3.CorsPolicy
                          allow_origin_string_match:
                            - exact: https://lightscope.example.com   # the page's origin
                          allow_methods: POST, GET, OPTIONS
                          allow_headers: content-type, x-grpc-web, x-user-agent, grpc-timeout, authorization
                          expose_headers: grpc-status, grpc-message, grpc-status-details-bin
                          max_age: "600"
                      routes:
                        - match:
                            safe_regex: { regex: "^/lightscope\\.v1\\.[A-Za-z]+/[A-Za-z]+$" }
                            headers:
                              - name: content-type
                                string_match: { prefix: application/grpc-web }
                          route:
                            cluster: lightscope_grpc
                            timeout: 0s          # streams end when the session does
                            max_stream_duration:
                              grpc_timeout_header_max: 0s   # honour the client's grpc-timeout
                        - match: { prefix: "/" }
                          route: { cluster: lightscope_http }
                http_filters:
                  - name: envoy.filters.http.grpc_web
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.grpc_web.v3.GrpcWeb
                  - name: envoy.filters.http.cors
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.cors.v3.Cors
                  - name: envoy.filters.http.router
                    typed_config:
                      "@type": type.googleapis.com/envoy.extensions.filters.http.router.v3.Router
  clusters:
    - name: lightscope_grpc
      type: STATIC
      connect_timeout: 1s
      typed_extension_protocol_options:
        envoy.extensions.upstreams.http.v3.HttpProtocolOptions:
          "@type": type.googleapis.com/envoy.extensions.upstreams.http.v3.HttpProtocolOptions
          explicit_http_config:
            http2_protocol_options:
              initial_stream_window_size: 1048576
      load_assignment:
        cluster_name: lightscope_grpc
        endpoints:
          - lb_endpoints:
              - endpoint:
                  address:
                    socket_address: { address: 127.0.0.1, port_value: 50051 }
    - name: lightscope_http
      type: STATIC
      connect_timeout: 1s
      load_assignment:
        cluster_name: lightscope_http
        endpoints:
          - lb_endpoints:
              - endpoint:
                  address:
                    socket_address: { address: 127.0.0.1, port_value: 8080 }
