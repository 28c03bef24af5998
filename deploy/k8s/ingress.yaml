# Optional: ingress-nginx with consistent hashing on the aircraft id, like
# docker/nginx.conf. upstream-hash-by takes an nginx variable; the
# $milstol_aircraft_id map comes from the controller's ConfigMap
# (http-snippet, see docs/deployment.md). Without it, hash on $request_uri:
# takeoff, landing and matrix of one id then hash apart.
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: milstol
  annotations:
    nginx.ingress.kubernetes.io/upstream-hash-by: "$milstol_aircraft_id"
    nginx.ingress.kubernetes.io/proxy-next-upstream: "error timeout http_502 http_503 non_idempotent"
    nginx.ingress.kubernetes.io/proxy-next-upstream-tries: "3"
    nginx.ingress.kubernetes.io/proxy-body-size: "4m"
spec:
  ingressClassName: nginx
  rules:
    - http:
        paths:
          - path: /
            pathType: Prefix
            backend:
              service:
                name: milstol
                port:
                  name: http
