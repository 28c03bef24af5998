openapi: 3.1.0
info:
  title: MILSTOL takeoff and landing performance service
  version: 0.1.0
paths: {}
