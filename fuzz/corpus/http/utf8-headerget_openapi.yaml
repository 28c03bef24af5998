GET /openapi.yaml HTTP/1.1
Host: fuzz
X-Note: café

