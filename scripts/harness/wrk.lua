-- wrk script of the bench, load and scale runs: one request kind per wrk process.
--
-- Arguments (after wrk's "--"), each key=value:
--   method, path, content_type, accept  the request line and headers (empty: none sent)
--   body=FILE            the request body, read as bytes (an empty file: no body)
--   status=N             the status every answer must have
--   expect=FILE          the exact body every answer with that status must have (empty: any)
--   expect_type=T        the media type those answers must have (Content-Type prefix; empty:
--                        any)
--   allow_503=1          503s are expected too (the overload check): each must carry
--                        Retry-After and be an application/problem+json document
--   timed=1              time each request from request() to response(); only meaningful
--                        with one connection per thread (-t N -c N), where they alternate
--   connections_per_thread=N   wrk's -c divided by -t, for counting stalled connections
--
-- Stalled connections: wrk counts a request only when its answer completes, so a connection
-- that never gets an answer (or that wrk stops using) shows in none of its counters. Each
-- connection has exactly one request outstanding between request() and response(), so the
-- most requests outstanding at once in a thread, over the last second or two, is its number of
-- live connections; the shortfall from connections_per_thread is reported as "stalled".
--
-- done() prints one line, "LOAD_RESULT {json}", that scripts/harness/wrk.py parses: wrk's totals,
-- latency percentiles in microseconds, socket errors, and this script's counters summed over
-- the threads.

local has_ffi, ffi = pcall(require, "ffi")
if not has_ffi then
  error("wrk.lua needs a wrk built with LuaJIT (its ffi module gives it a clock)")
end
ffi.cdef([[
  typedef struct { long tv_sec; long tv_nsec; } load_timespec;
  int clock_gettime(int clock_id, load_timespec *tp);
]])
local CLOCK_MONOTONIC = 1
local WINDOW_US = 1e6

local function now_us()
  local ts = ffi.new("load_timespec")
  ffi.C.clock_gettime(CLOCK_MONOTONIC, ts)
  return tonumber(ts.tv_sec) * 1e6 + tonumber(ts.tv_nsec) / 1e3
end

local function slurp(path)
  local file = assert(io.open(path, "rb"))
  local data = file:read("*a")
  file:close()
  return data
end

local function header(headers, wanted)
  for name, value in pairs(headers) do
    if string.lower(name) == wanted then
      return value
    end
  end
  return nil
end

local function starts_with(text, prefix)
  return prefix == "" or (text ~= nil and string.sub(text, 1, #prefix) == prefix)
end

-- Per-thread state. The counters are globals so that done() can read them with thread:get().
local request_bytes
local expected_status
local expected_body
local expected_type
local allow_503 = false
local timed = false
local started_us = nil

connections_per_thread = 0
requests_started = 0
responses = 0
window = -1 -- the current one-second window of the monotonic clock
window_outstanding = 0 -- most requests outstanding at once in that window
previous_outstanding = 0 -- the same in the window before it (0 if none)
class_1xx, class_2xx, class_3xx, class_4xx, class_5xx = 0, 0, 0, 0, 0
as_expected = 0 -- answers with the expected status
mismatched = 0 -- ... whose body or Content-Type was not the expected one
unexpected = 0 -- answers with any other status (503s included unless allowed)
got_503 = 0 -- allowed 503s
no_retry_after = 0 -- allowed 503s without a Retry-After header
not_problem = 0 -- allowed 503s that are not application/problem+json problem documents
first_problem = "" -- the first mismatched or unexpected answer, for the report
latency_expected = {} -- timed mode: microseconds of each expected answer
latency_503 = {} -- timed mode: microseconds of each allowed 503

function init(args)
  local config = {}
  for i = 0, #args do
    local arg = args[i]
    if arg ~= nil then
      local key, value = string.match(arg, "^([%w_]+)=(.*)$")
      if key ~= nil then
        config[key] = value
      end
    end
  end
  wrk.method = assert(config.method, "method= is required")
  wrk.path = assert(config.path, "path= is required")
  for name, key in pairs({["Content-Type"] = "content_type", Accept = "accept"}) do
    if config[key] ~= nil and config[key] ~= "" then
      wrk.headers[name] = config[key]
    end
  end
  local body = slurp(assert(config.body, "body= is required"))
  if body ~= "" then
    wrk.body = body
  end
  request_bytes = wrk.format()
  expected_status = assert(tonumber(config.status), "status= is required")
  expected_body = slurp(assert(config.expect, "expect= is required"))
  expected_type = config.expect_type or ""
  allow_503 = config.allow_503 == "1"
  timed = config.timed == "1"
  connections_per_thread =
    assert(tonumber(config.connections_per_thread), "connections_per_thread= is required")
end

function request()
  local now = now_us()
  if timed then
    started_us = now
  end
  requests_started = requests_started + 1
  local current = math.floor(now / WINDOW_US)
  if current ~= window then
    previous_outstanding = current == window + 1 and window_outstanding or 0
    window = current
    window_outstanding = 0
  end
  local outstanding = requests_started - responses
  if outstanding > window_outstanding then
    window_outstanding = outstanding
  end
  return request_bytes
end

local function note(status, body)
  if first_problem == "" then
    first_problem = tostring(status) .. " (" .. #body .. " bytes) " .. string.sub(body, 1, 300)
  end
end

function response(status, headers, body)
  local elapsed = nil
  if timed and started_us ~= nil then
    elapsed = now_us() - started_us
    started_us = nil
  end
  responses = responses + 1
  local class = math.floor(status / 100)
  if class == 1 then
    class_1xx = class_1xx + 1
  elseif class == 2 then
    class_2xx = class_2xx + 1
  elseif class == 3 then
    class_3xx = class_3xx + 1
  elseif class == 4 then
    class_4xx = class_4xx + 1
  else
    class_5xx = class_5xx + 1
  end
  if status == expected_status then
    as_expected = as_expected + 1
    local wrong_body = expected_body ~= "" and body ~= expected_body
    if wrong_body or not starts_with(header(headers, "content-type"), expected_type) then
      mismatched = mismatched + 1
      note(status, body)
    end
    if elapsed ~= nil then
      latency_expected[#latency_expected + 1] = elapsed
    end
  elseif status == 503 and allow_503 then
    got_503 = got_503 + 1
    if header(headers, "retry-after") == nil then
      no_retry_after = no_retry_after + 1
    end
    local is_problem = starts_with(header(headers, "content-type"), "application/problem+json")
    if not is_problem or not string.find(body, '"status":503', 1, true) then
      not_problem = not_problem + 1
      note(status, body)
    end
    if elapsed ~= nil then
      latency_503[#latency_503 + 1] = elapsed
    end
  else
    unexpected = unexpected + 1
    note(status, body)
  end
end

local threads = {}

function setup(thread)
  threads[#threads + 1] = thread
end

local COUNTERS = {
  "responses", "class_1xx", "class_2xx", "class_3xx", "class_4xx", "class_5xx",
  "as_expected", "mismatched", "unexpected", "got_503", "no_retry_after", "not_problem",
}

local function json_string(text)
  local escaped = string.gsub(text, '[%z\1-\31"\\\127-\255]', function(c)
    return string.format("\\u%04x", string.byte(c))
  end)
  return '"' .. escaped .. '"'
end

local function percentiles(samples)
  table.sort(samples)
  local n = #samples
  local function at(p)
    if n == 0 then
      return 0
    end
    local index = math.max(1, math.min(n, math.ceil(p / 100 * n)))
    return samples[index]
  end
  return string.format(
    '{"count": %d, "p50_us": %.1f, "p99_us": %.1f, "max_us": %.1f}',
    n, at(50), at(99), at(100)
  )
end

-- Live connections of a thread as it stopped: the most requests it had outstanding in the
-- last two windows, or at the very end.
local function live_connections(thread, now_window)
  local live = 0
  local last = thread:get("window")
  if last == now_window or last == now_window - 1 then
    live = math.max(thread:get("window_outstanding"), thread:get("previous_outstanding"))
  end
  return math.max(live, thread:get("requests_started") - thread:get("responses"))
end

function done(summary, latency, requests)
  local now_window = math.floor(now_us() / WINDOW_US)
  local stalled = 0
  local totals = {}
  for _, name in ipairs(COUNTERS) do
    totals[name] = 0
  end
  local problem = ""
  local expected_samples, samples_503 = {}, {}
  for _, thread in ipairs(threads) do
    local per_thread = thread:get("connections_per_thread")
    stalled = stalled + math.max(0, per_thread - live_connections(thread, now_window))
    for _, name in ipairs(COUNTERS) do
      totals[name] = totals[name] + (thread:get(name) or 0)
    end
    local first = thread:get("first_problem")
    if problem == "" and first ~= nil then
      problem = first
    end
    for _, value in ipairs(thread:get("latency_expected") or {}) do
      expected_samples[#expected_samples + 1] = value
    end
    for _, value in ipairs(thread:get("latency_503") or {}) do
      samples_503[#samples_503 + 1] = value
    end
  end
  local counters = {}
  for _, name in ipairs(COUNTERS) do
    counters[#counters + 1] = string.format('"%s": %d', name, totals[name])
  end
  local e = summary.errors
  io.write(string.format(
    'LOAD_RESULT {"requests": %d, "duration_us": %d, "bytes": %d, '
      .. '"p50_us": %.1f, "p99_us": %.1f, "p999_us": %.1f, "mean_us": %.1f, "max_us": %.1f, '
      .. '"errors": {"connect": %d, "read": %d, "write": %d, "timeout": %d, "status": %d}, '
      .. '"stalled": %d, "counters": {%s}, "first_problem": %s, '
      .. '"timed": {"expected": %s, "503": %s}}\n',
    summary.requests, summary.duration, summary.bytes,
    latency:percentile(50), latency:percentile(99), latency:percentile(99.9),
    latency.mean, latency.max,
    e.connect, e.read, e.write, e.timeout, e.status,
    stalled, table.concat(counters, ", "), json_string(problem),
    percentiles(expected_samples), percentiles(samples_503)))
end
