# kubectl apply -k deploy/k8s   (ingress.yaml is optional: add it to resources)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - pdb.yaml
  - hpa.yaml
images:
  - name: milstol
    newName: milstol
    newTag: latest
