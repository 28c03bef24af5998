-- wrk: a mix of valid and invalid requests, cached and not. Counts the
-- answers by class; done() prints them and server_errors (5xx) is what the
-- soak script checks.
local counter = 0
local threads = {}

function setup(thread)
  table.insert(threads, thread)
  thread:set("id", #threads)
end

local sample = '{"aircraft_id":"milstol-1973-sample","conditions":{"weight_lb":%s,"runway_altitude_ft":2500,' ..
               '"atmosphere":{"day":"hot"}},"rules":{"vmcg_kt":65,"vmca_kt":85}}'
local json_headers = {["Content-Type"] = "application/json"}

function init()
  ok, client_errors, server_errors = 0, 0, 0
end

function request()
  counter = counter + 1
  local kind = counter % 10
  if kind <= 3 then  -- cached
    return wrk.format("POST", "/v1/takeoff", json_headers, string.format(sample, "135000"))
  elseif kind <= 5 then  -- distinct weights: solved
    local w = string.format("%.3f", 100000 + counter * 0.01 + id * 0.001)
    return wrk.format("POST", "/v1/takeoff", json_headers, string.format(sample, w))
  elseif kind == 6 then  -- a rule broken: 422
    return wrk.format("POST", "/v1/takeoff", json_headers, string.format(sample, "-5"))
  elseif kind == 7 then  -- malformed JSON: 400
    return wrk.format("POST", "/v1/landing", json_headers, '{"conditions": [')
  elseif kind == 8 then  -- unknown id: 404
    return wrk.format("POST", "/v1/aircraft/00000000000000000000000000000000/takeoff", json_headers,
                      '{"conditions":{"weight_lb":1},"rules":{"vmcg_kt":65}}')
  else
    return wrk.format("GET", "/healthz")
  end
end

function response(status)
  if status >= 500 then server_errors = server_errors + 1
  elseif status >= 400 then client_errors = client_errors + 1
  else ok = ok + 1 end
end

function done(summary, latency, requests)
  local totals = {ok = 0, client_errors = 0, server_errors = 0}
  for _, t in ipairs(threads) do
    for k, _ in pairs(totals) do totals[k] = totals[k] + (t:get(k) or 0) end
  end
  io.write(string.format("answers: ok=%d client_errors=%d server_errors=%d socket_errors=%d\n", totals.ok,
                         totals.client_errors, totals.server_errors,
                         summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout))
end
