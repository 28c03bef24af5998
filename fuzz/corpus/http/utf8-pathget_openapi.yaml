GET /openapi.yaml%FF HTTP/1.1
Host: fuzz

