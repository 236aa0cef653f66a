apiVersion: v1
kind: Service
metadata:
  name: versor
  labels:
    app.kubernetes.io/name: versor
    app.kubernetes.io/component: api
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: versor
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
