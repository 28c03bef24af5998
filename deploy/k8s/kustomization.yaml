# kubectl apply -k deploy/k8s   (ingress.yaml is optional: add it to resources)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - pdb.yaml
  - hpa.yaml
# The nginx front's configuration, also what docker/compose.yaml mounts.
configMapGenerator:
  - name: milstol-nginx-front
    files:
      - nginx-front.conf
images:
  - name: milstol
    newName: milstol
    newTag: latest
