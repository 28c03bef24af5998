-- wrk: POST the file named by the BODY environment variable to PATH.
local f = assert(io.open(os.getenv("BODY"), "rb"))
wrk.method = "POST"
wrk.body = f:read("*a")
f:close()
wrk.headers["Content-Type"] = "application/json"
wrk.path = os.getenv("TARGET") or "/v1/takeoff"

function response(status)
  if status ~= 200 then errors_seen = (errors_seen or 0) + 1 end
end
