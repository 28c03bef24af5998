-- wrk: every request a takeoff at a weight no other request used, so each
-- one is solved (a cache miss).
local counter = 0
local threads = 0
-- OFFSET (lb) moves the weights, so that successive runs never repeat one.
local offset = tonumber(os.getenv("OFFSET") or "0")

function setup(thread)
  threads = threads + 1
  thread:set("id", threads)
end

function request()
  counter = counter + 1
  local weight = 100000 + offset + counter * 0.01 + (id or 0) * 0.001
  local body = string.format(
    '{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":%.3f,"runway_altitude_ft":2500,' ..
    '"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}}', weight)
  return wrk.format("POST", "/v1/takeoff", {["Content-Type"] = "application/json"}, body)
end
