# A headless Service: DNS returns every ready pod, so gRPC clients balance calls themselves with
# the round_robin policy (dns:///m3plan.<namespace>.svc.cluster.local:50051; docs/deploy.md), the
# way gRPC load-balances long-lived HTTP/2 connections. Not-ready (draining) pods drop out.
apiVersion: v1
kind: Service
metadata:
  name: m3plan
  labels: {app: m3plan}
spec:
  clusterIP: None
  selector: {app: m3plan}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
