GET /openapi.yaml?format=%ED%A0%80 HTTP/1.1
Host: fuzz

