# ClusterIP Service: kube-proxy spreads connections over the ready pods. A pod
# that does not hold an aircraft id answers 404 and the client posts the
# definition again (or sends it inline); for cache affinity put an
# id-hashing proxy in front (docker/nginx.conf, or ingress-nginx below).
apiVersion: v1
kind: Service
metadata:
  name: milstol
  labels:
    app.kubernetes.io/name: milstol
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: milstol
    app.kubernetes.io/component: server
  ports:
    - name: http
      port: 8080
      targetPort: http
      protocol: TCP
