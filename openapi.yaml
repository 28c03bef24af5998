openapi: 3.1.0
jsonSchemaDialect: https://json-schema.org/draft/2020-12/schema
info:
  title: MILSTOL takeoff and landing performance service
  version: 0.1.0
  summary: The 1973 MILSTOL powered-lift STOL takeoff and landing program as an HTTP/JSON service.
  description: |
    Balanced-field takeoff and no-flare landing performance of powered-lift STOL
    aircraft (mechanical flap / vectored thrust, externally blown flap, internally
    blown flap), computed as the 1973 Convair MILSTOL program computed them.

    ## Conventions

    - Every figure carries its unit in its name: `weight_lb`, `speed_kt` (knots),
      `distance_ft`, `time_s`, `rate_of_climb_fpm` (ft/min), `sink_rate_fps`
      (ft/s), `rotation_rate_dps` (deg/s), `temperature_F`. Descriptions name the
      1973 report's variable (VSC, DGLO, VMCGK, ...) where there is one.
    - Every optional input has the default of the 1973 listing's DATA statements;
      responses echo every input with its defaults filled in, so a response shows
      exactly what was solved.
    - Request objects are closed: a field the service does not know is refused
      with `422 unknown-field`, so a misspelling never silently becomes a default.
      A `null` value is taken as absent: the default applies to an optional
      field, and a required one is `422 invalid-field` ("is required").
    - Every run integrates the equations as the 1973 program did
      (`"accuracy": {"mode": "faithful"}`, the default) unless the request asks
      for `{"mode": "converged", "tolerance": 1e-8}` (an adaptive, error-controlled
      integration of the same equations; the `Accuracy` schema). Every route that
      solves takes `accuracy`, caches by it and echoes it.
    - Response objects may gain fields in later versions; clients should ignore
      fields they do not know.
    - JSON bodies are sent as `application/json` (any `+json` type, no
      Content-Type at all, and `application/x-www-form-urlencoded` as `curl -d`
      sends are accepted too, when the body parses as JSON). JSON text must be
      UTF-8 (RFC 8259 section 8.1), and so must the path, the query and every
      header value once percent-decoded: anything else is `400 invalid-utf8`.
    - Every response carries `X-Content-Type-Options: nosniff`,
      `X-Frame-Options: DENY` and a `Content-Security-Policy` that allows only
      the server's own scripts, styles and data (`frame-ancestors 'none'`).

    ## Aircraft ids, caching, routing

    An aircraft posted to `POST /v1/aircraft` (or sent inline as `aircraft`) is
    stored under its content hash: the first 32 hex digits of SHA-256 over the
    canonical JSON that the service writes from the typed definition (every field,
    defaults filled in, keys sorted, numbers as doubles). Key order, white space,
    omitted defaults and `1` vs `1.0` therefore do not change the id; any change of
    a value or of the name does. The report's sample aircraft is built in under the
    id `milstol-1973-sample` and is never evicted.

    Stored aircraft and results live in bounded least-recently-used caches, sized
    in bytes (`--aircraft-cache-bytes`, `--result-cache-bytes`, 64 MiB each by
    default). A result is cached under the hash of the aircraft id, the canonical
    conditions, the canonical rules and the options: the `X-Cache` response header
    says `hit` or `miss`. A `404 unknown-aircraft` for an id means it was never
    sent to this replica, was evicted, or the replica restarted: POST the
    definition again (the id will be the same) or send it inline. The
    `/v1/aircraft/{id}/...` routes carry the id in the path so that a load
    balancer can route all requests for one aircraft to one replica.

    ## Errors

    Every error is an RFC 9457 `application/problem+json` body whose `type` is
    `urn:milstol:problem:<slug>`; `pointer` (a JSON pointer into the request body)
    names the offending field where there is one, and `line` the input deck's line
    for deck errors. Slugs: `malformed-json`, `too-deep`, `incomplete-body`,
    `invalid-query`, `invalid-utf8` (400); `unknown-aircraft`, `not-found` (404);
    `method-not-allowed` (405, with `Allow`); `request-timeout` (408: the request
    line and headers took longer than 10 s, or the body came slower than 16 KiB/s
    after its first 5 s); `body-too-large`, `too-large`, `too-many-values` (413);
    `unsupported-media-type` (415); `wrong-type`, `invalid-field`,
    `unknown-field`, `grid-too-large`, `deck-syntax` (422); `internal` (500);
    `overloaded` (503, with `Retry-After`: too many connections, requests or
    bytes of request bodies at once); and `http-<status>` for what the HTTP layer
    refuses before a route runs (framing that RFC 9112 does not allow, such as two
    different `Content-Length` values, `Content-Length` with
    `Transfer-Encoding`, no `Host`, or a header over 8 KiB: `http-400`; a
    request line over 8 KiB: `http-414`; an `Expect` other than
    `100-continue`: `http-417`; more than 32 KiB or 100 header fields:
    `http-431`; a method or transfer coding the server does not implement:
    `http-501`; an HTTP version other than 1.0 and 1.1: `http-505`). A refusal
    made before routing closes the connection.

    A path that is not in this document answers `404 not-found`
    (`#/components/responses/NoSuchRoute`); a path that is, with a method it does
    not take, answers `405 method-not-allowed` with an `Allow` header
    (`#/components/responses/MethodNotAllowed`).

    ## Limits (defaults; each is a server option)

    Request body 4 MiB (`--max-body-bytes`; the largest aircraft the table limits
    allow, written with full precision, is about 1.9 MB); 262144 JSON values per
    body; 16 MiB of request bodies held at once (`--max-body-bytes-in-flight`,
    then `503`); 4096 connections (`--max-connections`, then `503`); request line
    and headers within 10 s of their first byte (`--header-timeout-ms`), bodies at
    16 KiB/s or faster after their first 5 s; JSON nesting 32 levels; 2000 cases
    per matrix, deck or chart (`--max-grid-cases`; a chart's weight limit counts
    as 30 cases); 1000 values per matrix or chart axis, 20 atmospheres;
    aerodynamic table axes 64 breakpoints, coefficient tables 40000 values,
    propulsion tables 256 values; aircraft name 200 characters; compute time 5 s
    per request, a deck's runs together (`--compute-deadline-ms`; a run cut short
    returns status `deadline_exceeded`); 512 requests queued or in flight
    (`--max-in-flight`) before `503`.
  contact:
    name: MILSTOL maintainers
servers:
  - url: /
    description: The server that serves this document (`http://localhost:8080` for `milstol-server` started with no options).
security: []
tags:
  - name: aircraft
    description: Aircraft definitions, stored by content hash.
  - name: performance
    description: Takeoff, landing and matrix runs.
  - name: analyses
    description: Planner analyses built on the solver runs - the field-length-limited weight, sensitivities, chart curves.
  - name: told
    description: The military takeoff and landing data (TOLD) card and its weight limit.
  - name: decks
    description: Original 1973 namelist input decks.
  - name: operations
    description: Health, readiness, metrics, this document and the web page.

paths:
  # A /v1/... route and its /v1/aircraft/{id}/... twin answer alike: the twin's
  # responses map carries a YAML anchor (&name) and the route refers to it
  # (*name). Response examples share the parts that are the same output (the
  # sample takeoff and landing, the rules echoed) the same way.
  /:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getWebPage
      summary: The web page
      description: The single-page client compiled into the binary, when it was built with one (`server/web/`); its files are served beside it (`/{asset}`).
      responses:
        '200':
          description: The page.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-No-Cache'
          content:
            text/html:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '404':
          $ref: '#/components/responses/NoSuchRoute'
          description: The binary was built without a web page.
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /{asset}:
    parameters:
      - name: asset
        in: path
        required: true
        description: A file of the web page, as the page names it (`app.js`, `style.css`, ...).
        schema:
          type: string
          pattern: '^[A-Za-z0-9._-]+$'
        example: app.js
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getWebAsset
      summary: A file of the web page
      description: The scripts, style sheets and images of the web page, compiled into the binary with it. Any other single-segment path is a 404.
      responses:
        '200':
          description: The file.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-No-Cache'
          content:
            text/javascript:
              schema:
                type: string
            text/css:
              schema:
                type: string
            image/svg+xml:
              schema:
                type: string
            image/png:
              schema:
                type: string
                contentMediaType: image/png
            application/json:
              schema: {}
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '404':
          $ref: '#/components/responses/NoSuchRoute'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /healthz:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getHealth
      summary: Liveness
      description: 200 while the process serves HTTP. Never shed with 503 (exempt from `--max-in-flight`).
      responses:
        '200':
          description: Alive.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
              examples:
                ok:
                  value:
                    status: ok
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'

  /readyz:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getReadiness
      summary: Readiness
      description: |
        200 while the server takes new work; 503 once it has been told to stop
        (SIGTERM) and is finishing the requests in flight. Never shed (exempt from
        `--max-in-flight`).
      responses:
        '200':
          description: Ready.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Readiness'
              examples:
                ready:
                  value:
                    status: ready
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          description: Draining after SIGTERM; take this replica out of rotation. The body is JSON, not a problem.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Readiness'
              examples:
                draining:
                  value:
                    status: draining

  /metrics:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getMetrics
      summary: Prometheus metrics
      description: |
        Prometheus text exposition format 0.0.4 (`Content-Type: text/plain;
        version=0.0.4`): `milstol_http_requests_total{method,route,status}`,
        `milstol_http_request_duration_seconds` (histogram by route),
        `milstol_http_requests_shed_total`, `milstol_http_requests_in_flight`,
        `milstol_aircraft_cache_*` and `milstol_result_cache_*` (hits, misses,
        evictions, entries, bytes, capacity_bytes), `milstol_solves_total{phase}`,
        `milstol_solver_balance_iterations_total`,
        `milstol_solver_stall_iterations_total`,
        `milstol_solver_not_converged_total`.
      responses:
        '200':
          description: The metrics.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
          content:
            text/plain:
              schema:
                type: string
              examples:
                excerpt:
                  summary: The first lines, from a server that has answered one GET /healthz
                  value: |
                    # HELP milstol_http_requests_total HTTP requests by route, method and status.
                    # TYPE milstol_http_requests_total counter
                    milstol_http_requests_total{method="GET",route="/healthz",status="200"} 1
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /openapi.yaml:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getOpenApi
      summary: This document
      description: The OpenAPI document compiled into the binary.
      responses:
        '200':
          description: The document.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-No-Cache'
          content:
            application/yaml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/schema/fields:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [operations]
      operationId: getFieldSchema
      summary: The input fields, with their units, defaults and rules
      description: |
        Every number and choice a client sets in the conditions, the takeoff
        and landing rules, the accuracy and the aircraft's scalars, from the
        server's own field lists: its name, a label, its unit, the 1973
        listing's name, whether it must be given, its default, and its rule in
        the JSON Schema keywords this document uses for the same field
        (`minimum`, `exclusiveMinimum`, `maximum`, `exclusiveMaximum`,
        `multipleOf`, `enum`; `range_by_unit` where the range depends on the
        unit given beside the value). The web page builds its form from it and checks
        what is typed with the same rules; the contract test holds this
        document's schemas against it.
      responses:
        '200':
          description: The field lists.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-No-Cache'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FieldSchema'
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [aircraft]
      operationId: listAircraft
      summary: List the aircraft this replica holds
      description: The built-in aircraft, and the ids of the stored ones, most recently used first.
      responses:
        '200':
          description: The aircraft.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AircraftList'
              examples:
                after-one-post:
                  summary: After a renamed copy of the sample definition was posted once
                  value:
                    builtin:
                    - href: /v1/aircraft/milstol-1973-sample
                      id: milstol-1973-sample
                      content_id: 82ebbfddf460dba646da9aeb0743de5f
                      name: GE 13-F28 engine sample case, externally blown flap
                    stored: [1844e25379082f26e9fc96de4968c1f2]
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'
    post:
      tags: [aircraft]
      operationId: createAircraft
      summary: Store an aircraft definition
      description: |
        Validates the definition, builds its tables and stores it under its content
        hash (see the introduction). 201 when this replica did not hold it, 200 when
        it did; both give the id in the body, `Location` and `ETag`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/AircraftDefinition'
            examples:
              sample:
                summary: The report's sample aircraft
                x-source: docs/examples/sample-aircraft.json
                value:
                  name: GE 13-F28 engine sample case, externally blown flap
                  configuration: externally_blown_flap
                  wing_area_ft2: 1550.0
                  wing_span_ft: 0.0
                  quarter_chord_height_ft: 0.0
                  wing_incidence_deg: 0.0
                  flat_plate_drag_area_ft2: 0.0
                  lift_dumpers:
                    delta_cl: -2.0
                    delta_cd: 0.25
                  engine_out_controls:
                    delta_cl: -0.45
                    delta_cd: 0.06
                  takeoff_limits:
                    stall_alpha_deg: 27.0
                    max_alpha_deg: 20.0
                    ground_contact_alpha_deg: 20.0
                  landing_limits:
                    stall_alpha_deg: 24.0
                    max_alpha_deg: 18.0
                    ground_contact_alpha_deg: 20.0
                  aero_tables:
                    alpha_deg: &sample-alpha-deg [-4.0, 0.0, 4.0, 8.0, 12.0, 16.0, 20.0, 24.0, 28.0, 32.0]
                    thrust_coefficient: &sample-thrust-coefficient [0.0, 1.0, 3.0, 5.0]
                    flap_deg: &sample-flap-deg [0.0, 30.0, 60.0, 80.0]
                    lift_coefficient: &sample-lift-coefficient [-0.25, 0.03, 0.35, 0.67, 0.99, 1.3, 1.62, 1.94, 2.25, 2.5, -0.35, 0.01, 0.34, 0.74,
                      1.14, 1.51, 1.91, 2.3, 2.7, 3.1, -0.75, -0.25, 0.33, 0.84, 1.39, 1.93, 2.47, 2.99, 3.52, 4.0, -1.0,
                      -0.35, 0.31, 0.96, 1.63, 2.31, 2.98, 3.64, 4.31, 4.9, 0.65, 1.19, 1.51, 1.83, 2.19, 2.52, 2.82, 3.09,
                      3.18, 3.0, 0.95, 1.44, 1.96, 2.49, 3.01, 3.53, 4.05, 4.48, 4.65, 4.5, 1.3, 1.98, 2.66, 3.38, 4.02,
                      4.72, 5.39, 6.07, 6.71, 7.1, 1.5, 2.33, 3.14, 3.93, 4.73, 5.53, 6.28, 7.11, 7.87, 8.5, 1.35, 1.65,
                      1.96, 2.28, 2.59, 2.9, 3.21, 3.5, 3.33, 3.0, 2.5, 2.91, 3.37, 3.81, 4.29, 4.76, 5.18, 5.45, 5.26,
                      5.0, 3.8, 4.43, 5.03, 5.647, 6.28, 6.83, 7.3, 7.65, 7.9, 8.0, 4.8, 5.45, 6.12, 6.8, 7.48, 8.13, 8.87,
                      9.11, 9.42, 9.5, 1.35, 1.65, 1.96, 2.28, 2.59, 2.9, 3.21, 3.5, 3.33, 3.0, 2.5, 2.91, 3.37, 3.81, 4.29,
                      4.76, 5.18, 5.45, 5.26, 5.0, 3.8, 4.43, 5.03, 5.66, 6.28, 6.83, 7.3, 7.65, 7.9, 8.0, 4.8, 5.45, 6.12,
                      6.8, 7.48, 8.13, 8.87, 9.11, 9.42, 9.5]
                    drag_coefficient: &sample-drag-coefficient [0.15, 0.15, 0.15, 0.16, 0.19, 0.2, 0.22, 0.26, 0.33, 0.45, -0.9, -0.9, -0.88, -0.85,
                      -0.82, -0.78, -0.73, -0.67, -0.58, -0.4, -2.9, -2.9, -2.85, -2.83, -2.79, -2.73, -2.66, -2.55, -2.41,
                      -2.1, -4.9, -4.9, -4.85, -4.83, -4.77, -4.68, -4.56, -4.43, -4.23, -3.9, 0.21, 0.21, 0.24, 0.3, 0.38,
                      0.47, 0.58, 0.71, 0.91, 0.65, -0.42, -0.42, -0.36, -0.26, -0.12, 0.08, 0.32, 0.54, 0.83, 0.55, -2.02,
                      -2.02, -1.95, -1.8, -1.57, -1.28, -0.93, -0.51, 0.01, 0.4, -3.02, -3.02, -2.96, -2.81, -2.57, -2.22,
                      -1.89, -1.24, -0.56, 0.1, 0.35, 0.35, 0.39, 0.45, 0.53, 0.63, 0.76, 0.94, 1.15, 0.65, 0.34, 0.34,
                      0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25, -0.4, -0.3, -0.05, 0.26, 0.63, 1.04, 1.47, 1.8, 2.13,
                      2.25, -0.8, -0.7, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.2, 2.3, 0.35, 0.35, 0.39, 0.45, 0.53, 0.63,
                      0.76, 0.94, 1.15, 0.65, 0.34, 0.34, 0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25, -0.4, -0.3, -0.05,
                      0.26, 0.63, 1.04, 1.47, 1.8, 2.13, 2.25, -0.8, -0.7, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.2, 2.3]
                  propulsion:
                    engine_count: 4.0
                    scale: 1.0
                    thrust_incidence_deg: 0.0
                    reverse_mode: all_engines
                    airspeed_kt: &sample-airspeed-kt [0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0, 160.0, 180.0, 200.0]
                    max_gross_thrust_lb: &sample-max-gross-thrust-lb [16480.0, 16600.0, 16735.0, 16893.0, 17098.0, 17400.0, 17707.0, 18029.0, 18378.0,
                      18773.0, 19269.0]
                    ram_drag_lb: &sample-ram-drag-lb [0.0, 693.0, 1386.0, 2080.0, 2773.0, 3466.0, 4160.0, 4901.0, 5649.0, 6412.0, 7210.0]
                    idle_gross_thrust_lb: &sample-idle-gross-thrust-lb [490.0, 370.0, 260.0, 155.0, 65.0, -30.0, -125.0, -210.0, -295.0, -370.0, -450.0]
                    reverse_thrust_lb: &sample-reverse-thrust-lb [0.0, -3000.0, -6000.0, -7410.0, -7190.0, -6970.0, -6780.0, -6580.0, -6400.0, -6210.0,
                      -6050.0]
      responses:
        '200':
          description: This replica already held the definition.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Location:
              $ref: '#/components/headers/Location'
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AircraftCreated'
              examples:
                known:
                  value:
                    created: false
                    href: /v1/aircraft/82ebbfddf460dba646da9aeb0743de5f
                    id: 82ebbfddf460dba646da9aeb0743de5f
        '201':
          description: Stored now.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            Location:
              $ref: '#/components/headers/Location'
            ETag:
              $ref: '#/components/headers/ETag'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AircraftCreated'
              examples:
                created:
                  summary: A copy of the sample definition named "a client copy of the sample"
                  value:
                    created: true
                    href: /v1/aircraft/1844e25379082f26e9fc96de4968c1f2
                    id: 1844e25379082f26e9fc96de4968c1f2
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'
        '507':
          $ref: '#/components/responses/StoreTooSmall'

  /v1/aircraft/{id}:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    get:
      tags: [aircraft]
      operationId: getAircraft
      summary: An aircraft's canonical definition
      description: |
        The canonical JSON the id was computed from: every field, defaults filled
        in, keys sorted. Immutable: it is served with `Cache-Control: public,
        max-age=31536000, immutable` and the `ETag` `"<id>"`; `If-None-Match` with
        that ETag (or the bare id, or `*`) answers 304 with no body.
      parameters:
        - $ref: '#/components/parameters/IfNoneMatch'
      responses:
        '200':
          description: The definition.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-Immutable'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CanonicalAircraftDefinition'
              examples:
                sample:
                  summary: GET /v1/aircraft/milstol-1973-sample
                  value:
                    aero_tables:
                      alpha_deg: *sample-alpha-deg
                      drag_coefficient: *sample-drag-coefficient
                      flap_deg: *sample-flap-deg
                      lift_coefficient: *sample-lift-coefficient
                      thrust_coefficient: *sample-thrust-coefficient
                    configuration: externally_blown_flap
                    engine_out_controls:
                      delta_cd: 0.06
                      delta_cl: -0.45
                    flat_plate_drag_area_ft2: 0.0
                    landing_limits:
                      ground_contact_alpha_deg: 20.0
                      max_alpha_deg: 18.0
                      stall_alpha_deg: 24.0
                    lift_dumpers:
                      delta_cd: 0.25
                      delta_cl: -2.0
                    name: GE 13-F28 engine sample case, externally blown flap
                    propulsion:
                      airspeed_kt: *sample-airspeed-kt
                      engine_count: 4.0
                      idle_gross_thrust_lb: *sample-idle-gross-thrust-lb
                      max_gross_thrust_lb: *sample-max-gross-thrust-lb
                      ram_drag_lb: *sample-ram-drag-lb
                      reverse_mode: all_engines
                      reverse_thrust_lb: *sample-reverse-thrust-lb
                      scale: 1.0
                      slot_thrust_lb: []
                      thrust_incidence_deg: 0.0
                      windmill_drag_lb: []
                    quarter_chord_height_ft: 0.0
                    takeoff_limits:
                      ground_contact_alpha_deg: 20.0
                      max_alpha_deg: 20.0
                      stall_alpha_deg: 27.0
                    wing_area_ft2: 1550.0
                    wing_incidence_deg: 0.0
                    wing_span_ft: 0.0
        '304':
          description: The client's copy (If-None-Match) is current. No body.
          headers:
            X-Request-Id:
              $ref: '#/components/headers/X-Request-Id'
            ETag:
              $ref: '#/components/headers/ETag'
            Cache-Control:
              $ref: '#/components/headers/Cache-Control-Immutable'
        '400':
          $ref: '#/components/responses/BadHttpRequest'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/takeoff:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: takeoffById
      summary: Balanced-field takeoff of a stored aircraft
      description: As `POST /v1/takeoff`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffByIdRequest'
            examples:
              sample:
                $ref: '#/components/examples/TakeoffById'
      responses: &takeoff-responses
        '200':
          $ref: '#/components/responses/TakeoffOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/landing:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: landingById
      summary: No-flare landing of a stored aircraft
      description: As `POST /v1/landing`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingByIdRequest'
            examples:
              sample:
                $ref: '#/components/examples/LandingById'
      responses: &landing-responses
        '200':
          $ref: '#/components/responses/LandingOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/matrix:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: matrixById
      summary: A grid of takeoffs and landings of a stored aircraft
      description: As `POST /v1/performance/matrix`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MatrixByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/matrix
                x-source: docs/examples/sample-matrix.json
                value:
                  weights_lb: [125000, 135000]
                  runway_altitudes_ft: [2500]
                  atmospheres:
                    - day: hot
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
      responses: &matrix-responses
        '200':
          $ref: '#/components/responses/MatrixOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableGrid'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/takeoff/weight-limit:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: takeoffWeightLimitById
      summary: The heaviest takeoff weight a runway takes, for a stored aircraft
      description: As `POST /v1/takeoff/weight-limit`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffWeightLimitByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/takeoff/weight-limit
                x-source: docs/examples/sample-takeoff-weight-limit.json
                value:
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                  rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  runway_length_available_ft: 2500
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: &takeoff-weight-limit-responses
        '200':
          $ref: '#/components/responses/TakeoffWeightLimitOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/landing/weight-limit:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: landingWeightLimitById
      summary: The heaviest landing weight a landing distance takes, for a stored aircraft
      description: As `POST /v1/landing/weight-limit`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingWeightLimitByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/landing/weight-limit
                x-source: docs/examples/sample-landing-weight-limit.json
                value:
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                  rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
                  landing_distance_available_ft: 1400
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: &landing-weight-limit-responses
        '200':
          $ref: '#/components/responses/LandingWeightLimitOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/takeoff/sensitivities:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: takeoffSensitivitiesById
      summary: How the balanced field length moves with weight, altitude, temperature and wind, for a stored aircraft
      description: As `POST /v1/takeoff/sensitivities`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffSensitivitiesByIdRequest'
            examples:
              sample:
                $ref: '#/components/examples/TakeoffById'
      responses: &takeoff-sensitivities-responses
        '200':
          $ref: '#/components/responses/TakeoffSensitivitiesOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/landing/sensitivities:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: landingSensitivitiesById
      summary: How the landing distance moves with weight, altitude, temperature and wind, for a stored aircraft
      description: As `POST /v1/landing/sensitivities`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingSensitivitiesByIdRequest'
            examples:
              sample:
                $ref: '#/components/examples/LandingById'
      responses: &landing-sensitivities-responses
        '200':
          $ref: '#/components/responses/LandingSensitivitiesOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/charts:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/ChartFormat'
      - $ref: '#/components/parameters/ChartTable'
      - $ref: '#/components/parameters/ChartAccept'
    post:
      tags: [analyses]
      operationId: chartsById
      summary: Chart curves, as JSON or CSV, for a stored aircraft
      description: As `POST /v1/charts`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ChartsByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/charts
                x-source: docs/examples/sample-charts.json
                value:
                  weights_lb: [125000, 135000]
                  runway_altitudes_ft: [0, 2500]
                  atmospheres:
                    - day: hot
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
                  runway_length_available_ft: 2500
                  landing_distance_available_ft: 1400
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: &charts-responses
        '200':
          $ref: '#/components/responses/ChartsOk'
        '400':
          $ref: '#/components/responses/BadRequestCharts'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableGrid'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/told:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/ToldFormat'
      - $ref: '#/components/parameters/ToldAccept'
    post:
      tags: [told]
      operationId: toldById
      summary: The TOLD card for a stored aircraft, as JSON or text
      description: As `POST /v1/told`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ToldByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/told
                x-source: docs/examples/sample-told.json
                value:
                  conditions:
                    weight_lb: 135000
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                    runway:
                      distances:
                        takeoff_run_available_ft: 2500
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
      responses: &told-responses
        '200':
          $ref: '#/components/responses/ToldOk'
        '400':
          $ref: '#/components/responses/BadRequestTold'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/aircraft/{id}/told/weight-limit:
    parameters:
      - $ref: '#/components/parameters/AircraftId'
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [told]
      operationId: toldWeightLimitById
      summary: The heaviest weight whose TOLD card has a decision speed, for a stored aircraft
      description: As `POST /v1/told/weight-limit`, with the aircraft named by the path.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ToldWeightLimitByIdRequest'
            examples:
              sample:
                summary: POST /v1/aircraft/milstol-1973-sample/told/weight-limit
                x-source: docs/examples/sample-told-weight-limit.json
                value:
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                    runway:
                      distances:
                        takeoff_run_available_ft: 2500
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: &told-weight-limit-responses
        '200':
          $ref: '#/components/responses/ToldWeightLimitOk'
        '400':
          $ref: '#/components/responses/BadRequestJson'
        '404':
          $ref: '#/components/responses/UnknownAircraft'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableJson'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

  /v1/takeoff:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: takeoff
      summary: Balanced-field takeoff
      description: |
        Solves one balanced-field takeoff (report figure 1-1): the engine-failure
        speed V1 at which continuing (engine out at V1, rotation at VR, liftoff at
        VLOF) and aborting (reaction time, braking delay, stop) need the same
        distance. The aircraft is given inline (`aircraft`, stored as if posted) or
        by id (`aircraft_id`): exactly one of the two.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffRequest'
            examples:
              sample:
                $ref: '#/components/examples/Takeoff'
              sample-with-history:
                summary: The same, with every printed condition
                x-source: docs/examples/sample-takeoff-history.json
                value:
                  aircraft_id: milstol-1973-sample
                  conditions:
                    weight_lb: 135000
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                  rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  options:
                    history: conditions
      responses: *takeoff-responses

  /v1/landing:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: landing
      summary: No-flare landing
      description: |
        Solves one landing (report figure 1-2): a steady approach over the obstacle
        at the approach speed, touchdown without flare, derotation to the nosewheel,
        then lift dumpers, brakes and reverse thrust to a stop. The aircraft is
        given inline (`aircraft`) or by id (`aircraft_id`): exactly one of the two.
        `rules` may be omitted (every landing rule has a default).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingRequest'
            examples:
              sample:
                $ref: '#/components/examples/Landing'
      responses: *landing-responses

  /v1/performance/matrix:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [performance]
      operationId: matrix
      summary: A grid of takeoffs and landings
      description: |
        Every combination of the axes (weights x runway altitudes x headwinds x
        atmospheres), each case solved as an independent run with the takeoff
        rules, the landing rules, or both; cases run in parallel and come from the
        result cache when they can (`X-Cache-Hits` counts them). Cases are ordered
        atmosphere (outermost), headwind, runway altitude, weight (fastest). At most
        `--max-grid-cases` (2000) cases: more is `422 grid-too-large`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MatrixRequest'
            examples:
              sample:
                summary: Two weights of the sample case, takeoff and landing
                x-source: docs/examples/sample-matrix.json
                value:
                  aircraft_id: milstol-1973-sample
                  weights_lb: [125000, 135000]
                  runway_altitudes_ft: [2500]
                  atmospheres:
                    - day: hot
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
      responses: *matrix-responses

  /v1/takeoff/weight-limit:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: takeoffWeightLimit
      summary: The heaviest takeoff weight a runway takes
      description: |
        Finds the field-length-limited takeoff weight: the heaviest weight in
        `min_weight_lb` to `max_weight_lb` whose takeoff balances (`balanced` or
        `balanced_at_vmcg`) with a balanced field length within
        `runway_length_available_ft` and, when `min_climb_rate_fpm` is given, an
        engine-out climb rate at liftoff of at least that. The search brackets the
        limit with solver runs (a safeguarded secant search; every figure is a
        solver run's) until the bracket is `weight_tolerance_lb` wide or the
        lighter end is within 0.25 ft of the runway. `weight_limit` says what
        binds, the bracket's other end, and whether the field length jumps across
        the bracket (a 1% raise of the liftoff speed: then no weight balances
        within a foot of the runway); `result` is the takeoff at the weight found,
        with its history when `options` asks. Cached like a takeoff (`X-Cache`).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffWeightLimitRequest'
            examples:
              sample:
                summary: The sample aircraft on a 2500 ft runway
                x-source: docs/examples/sample-takeoff-weight-limit.json
                value:
                  aircraft_id: milstol-1973-sample
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                  rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  runway_length_available_ft: 2500
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: *takeoff-weight-limit-responses

  /v1/landing/weight-limit:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: landingWeightLimit
      summary: The heaviest landing weight a landing distance takes
      description: |
        As `POST /v1/takeoff/weight-limit` for the landing: the heaviest weight in
        the range whose landing ends `ok` with a total distance (over the obstacle
        to the stop) within `landing_distance_available_ft`. `rules` may be omitted.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingWeightLimitRequest'
            examples:
              sample:
                summary: The sample aircraft with 1400 ft to land in
                x-source: docs/examples/sample-landing-weight-limit.json
                value:
                  aircraft_id: milstol-1973-sample
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                  rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
                  landing_distance_available_ft: 1400
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: *landing-weight-limit-responses

  /v1/takeoff/sensitivities:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: takeoffSensitivities
      summary: How the balanced field length moves with weight, altitude, temperature and wind
      description: |
        The derivatives of the balanced field length with respect to the weight,
        the runway altitude, the temperature and the headwind at the conditions
        given, each by a difference of solver runs (no formula stands in for the
        solver): central, `(f(x+h) - f(x-h)) / 2h`, by default; a second-order
        one-sided difference (`forward`) from a zero headwind or at an end of the
        valid range; a first-order one-sided difference (`forward` or `backward`)
        on the side that shares the base run's discrete choices when a liftoff
        speed raise, a switch of what sets the liftoff speed, or a change of status
        lies within the step (`spans_jump`, `jump_ft` and `note` say so). The
        temperature is differenced about the day's temperature at the runway
        altitude, held as a user temperature. The body is that of `POST
        /v1/takeoff` (without `options`) plus optional `steps` and `accuracy`.
        Cached (`X-Cache`).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TakeoffSensitivitiesRequest'
            examples:
              sample:
                $ref: '#/components/examples/Takeoff'
      responses: *takeoff-sensitivities-responses

  /v1/landing/sensitivities:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [analyses]
      operationId: landingSensitivities
      summary: How the landing distance moves with weight, altitude, temperature and wind
      description: As `POST /v1/takeoff/sensitivities` for the total landing distance; the body is that of `POST /v1/landing` (without `options`) plus optional `steps` and `accuracy`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/LandingSensitivitiesRequest'
            examples:
              sample:
                $ref: '#/components/examples/Landing'
      responses: *landing-sensitivities-responses

  /v1/charts:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/ChartFormat'
      - $ref: '#/components/parameters/ChartTable'
      - $ref: '#/components/parameters/ChartAccept'
    post:
      tags: [analyses]
      operationId: charts
      summary: Chart curves, as JSON or CSV
      description: |
        The data of performance charts: a curve for every runway altitude x
        atmosphere (altitude outer), each with a summary of the takeoff and/or the
        landing at every weight (as `POST /v1/takeoff` and `POST /v1/landing` give
        them, without history) and, when a distance available is given, the
        field-length-limited weight of that curve (as `POST /v1/takeoff/weight-limit`
        and `POST /v1/landing/weight-limit` give it). `takeoff_rules` and
        `landing_rules` select the phases. Curves are solved in parallel and
        cached one by one (`X-Cache-Hits` counts the curves from the cache); the
        answer does not depend on how many threads shared the work.

        Weights x altitudes x atmospheres must be at most `--max-grid-cases`
        (2000), where each weight limit counts as 30 cases (a search takes about
        20 runs): more is `422 grid-too-large`.

        `?format=csv` (or `Accept: text/csv`, when it is not outweighed by
        `application/json`) answers RFC 4180 CSV (CRLF line ends, a header row,
        numbers written as the JSON writes them, empty cells for a phase not
        asked, `Content-Disposition: attachment`): one row per curve point, or with
        `?table=weight-limits` one row per curve with its weight limits.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ChartsRequest'
            examples:
              sample:
                summary: Two weights at two altitudes on a hot day, with both weight limits
                x-source: docs/examples/sample-charts.json
                value:
                  aircraft_id: milstol-1973-sample
                  weights_lb: [125000, 135000]
                  runway_altitudes_ft: [0, 2500]
                  atmospheres:
                    - day: hot
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
                  runway_length_available_ft: 2500
                  landing_distance_available_ft: 1400
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: *charts-responses

  /v1/told:
    parameters:
      - $ref: '#/components/parameters/RequestId'
      - $ref: '#/components/parameters/ToldFormat'
      - $ref: '#/components/parameters/ToldAccept'
    post:
      tags: [told]
      operationId: told
      summary: The military TOLD card for one weight on a declared runway, as JSON or text
      description: |
        The takeoff and landing data card (docs/method.md, "TOLD"; docs/user-guide.md,
        "TOLD card"): the critical field length against TORA; the refusal speed
        (the highest speed from which the 1973 abort stops within ASDA), the
        minimum go speed (the lowest engine failure speed from which the engine-out
        takeoff reaches liftoff within TORA, or the screen within TODA with
        `go_to_screen`), the brake-energy speed (with the aircraft's
        `brakes_and_tires`), the decision speed S1 between max(VMCG, minimum go
        speed) and min(refusal speed, VR, brake-energy speed) or, when those cross,
        `no_decision_speed` with the shortfall; the acceleration check; rotation,
        liftoff and climb-out speeds; the engine-out climb; the all-engines
        distances and reference zero (the screen height, 50 ft by default); the
        tire speed check; with `landing_rules`, the landing against LDA. Every speed
        and distance is given as computed (`kt`, `ft`) and as the card prints it
        (`card_kt`, `card_ft`: limit speeds rounded to their safe side, distances up
        to 10 ft). The rules are the military set (milstol-1973): far-25 is `422`.
        A card is cached like a run.

        `?format=text` (or `Accept: text/plain`, unless outweighed by
        `application/json`) answers the card as 72-column text a crew can print.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ToldRequest'
            examples:
              sample:
                summary: The sample at 135,000 lb on a 2,500 ft runway, 2,500 ft, hot day, with the landing
                x-source: docs/examples/sample-told.json
                value:
                  aircraft_id: milstol-1973-sample
                  conditions:
                    weight_lb: 135000
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                    runway:
                      distances:
                        takeoff_run_available_ft: 2500
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  landing_rules:
                    flap_deg: 50
                    max_sink_rate_fps: 12
      responses: *told-responses

  /v1/told/weight-limit:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [told]
      operationId: toldWeightLimit
      summary: The heaviest weight whose TOLD card has a decision speed on a declared runway
      description: |
        Searches `min_weight_lb` to `max_weight_lb` for the heaviest weight whose
        card (as `POST /v1/told` gives it, without the landing) has a decision speed
        S1 on the runway of `conditions` (its TORA declared), and, with
        `min_climb_rate_fpm`, whose engine-out climb rate at liftoff reaches it.
        `binding_constraint` is `decision_speed` when the bounds of S1 meet there
        (`lower_bound` and `upper_bound` say which speeds), `climb_rate`,
        `max_weight`, or `solver_status`. The card at the weight found is `card`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ToldWeightLimitRequest'
            examples:
              sample:
                summary: The sample on a 2,500 ft runway at 2,500 ft on a hot day
                x-source: docs/examples/sample-told-weight-limit.json
                value:
                  aircraft_id: milstol-1973-sample
                  conditions:
                    runway_altitude_ft: 2500
                    atmosphere:
                      day: hot
                    runway:
                      distances:
                        takeoff_run_available_ft: 2500
                  takeoff_rules:
                    vmcg_kt: 65
                    vmca_kt: 85
                  min_weight_lb: 100000
                  max_weight_lb: 200000
      responses: *told-weight-limit-responses

  /v1/decks:
    parameters:
      - $ref: '#/components/parameters/RequestId'
    post:
      tags: [decks]
      operationId: runDeck
      summary: Run an original 1973 input deck
      description: |
        Reads a MILSTOL input deck (CDC Fortran namelist cards, report Tables 4-1
        to 4-7; see docs/deck-format.md) the way PROGRAM MILSTOL read it, and runs
        every takeoff (EXSEQ 5) and landing (EXSEQ 6) it asks for, each over its
        matrix of runway altitudes (HFL) by weights (WTL). Each run's aircraft is
        stored as if posted, so its `aircraft_id` can be used afterwards. Syntax and
        structure errors are `422 deck-syntax` with the deck `line`; physics errors
        are `422 invalid-field` with the `line` of the run's namelist MAIN and a
        `pointer` under `/runs/<i>`. Send the deck as `text/plain`
        (`application/octet-stream`, `application/x-www-form-urlencoded` and no
        Content-Type are accepted too); at most 1,000,000 characters, 100 runs.
      requestBody:
        required: true
        content:
          text/plain:
            schema:
              type: string
              maxLength: 1000000
            examples:
              sample:
                summary: The report's sample deck
                x-source: tests/data/sample-deck.txt
                value: |
                    $MAIN NWT=1, WTL=135000., NHF=1, HFL=2500., IATM=3, VWK=0.,
                     INSEQ=2,5,3,4,7, EXSEQ=5,7 $
                     GE 13-F28 ENGINE   SAMPLE CASE
                    FOR AN EXTERNALLY BLOWN FLAP CONFIGURATION
                    $TAKEOF1 VSC=1.05, DFLP=25., RCOEF=0.1, BCOEF=0.3, VMCGK=65., VMCAK=85.,
                     ROTATN=8., TIMR=1., TIMB=2., DGLO=0.1, ROTPT=0. $
                    $AERT1 S=1550., ALPMX=20., GALMX=20., ACLMD=27., JFIG=2, DCLSP=-2.0,
                     DCDSP=0.25, EODCL=-0.45, EODCD=0.06,
                     NX=10, NY=4, NZ=4,
                     XC= -4.,0.,4.,8.,12.,16.,20.,24.,28.,32.,
                     YC= 0.0,1.0,3.0,5.0,
                     ZC= 0.0,30.0,60.0,80.0,
                     CLA=
                    -0.25, 0.03, 0.35, 0.67, 0.99, 1.30, 1.62, 1.94, 2.25, 2.50,
                    -0.35, 0.01, 0.34, 0.74, 1.14, 1.51, 1.91, 2.30, 2.70, 3.10,
                    -0.75, -0.25, 0.33, 0.84, 1.39, 1.93, 2.47, 2.99, 3.52, 4.00,
                    -1.00, -0.35, 0.31, 0.96, 1.63, 2.31, 2.98, 3.64, 4.31, 4.90,
                    0.65, 1.19, 1.51, 1.83, 2.19, 2.52, 2.82, 3.09, 3.18, 3.00,
                    0.95, 1.44, 1.96, 2.49, 3.01, 3.53, 4.05, 4.48, 4.65, 4.50,
                    1.30, 1.98, 2.66, 3.38, 4.02, 4.72, 5.39, 6.07, 6.71, 7.10,
                    1.50, 2.33, 3.14, 3.93, 4.73, 5.53, 6.28, 7.11, 7.87, 8.50,
                    1.35, 1.65, 1.96, 2.28, 2.59, 2.90, 3.21, 3.50, 3.33, 3.00,
                    2.50, 2.91, 3.37, 3.81, 4.29, 4.76, 5.18, 5.45, 5.26, 5.00,
                    3.80, 4.43, 5.03, 5.647, 6.28, 6.83, 7.30, 7.65, 7.90, 8.00,
                    4.80, 5.45, 6.12, 6.80, 7.48, 8.13, 8.87, 9.11, 9.42, 9.50,
                    1.35, 1.65, 1.96, 2.28, 2.59, 2.90, 3.21, 3.50, 3.33, 3.00,
                    2.50, 2.91, 3.37, 3.81, 4.29, 4.76, 5.18, 5.45, 5.26, 5.00,
                    3.80, 4.43, 5.03, 5.66, 6.28, 6.83, 7.30, 7.65, 7.90, 8.00,
                    4.80, 5.45, 6.12, 6.80, 7.48, 8.13, 8.87, 9.11, 9.42, 9.50,
                     CDA=
                    0.15, 0.15, 0.15, 0.16, 0.19, 0.20, 0.22, 0.26, 0.33, 0.45,
                    -0.90, -0.90, -0.88, -0.85, -0.82, -0.78, -0.73, -0.67, -0.58, -0.40,
                    -2.90, -2.90, -2.85, -2.83, -2.79, -2.73, -2.66, -2.55, -2.41, -2.10,
                    -4.90, -4.90, -4.85, -4.83, -4.77, -4.68, -4.56, -4.43, -4.23, -3.90,
                    0.21, 0.21, 0.24, 0.30, 0.38, 0.47, 0.58, 0.71, 0.91, 0.65,
                    -0.42, -0.42, -0.36, -0.26, -0.12, 0.08, 0.32, 0.54, 0.83, 0.55,
                    -2.02, -2.02, -1.95, -1.80, -1.57, -1.28, -0.93, -0.51, 0.01, 0.40,
                    -3.02, -3.02, -2.96, -2.81, -2.57, -2.22, -1.89, -1.24, -0.56, 0.10,
                    0.35, 0.35, 0.39, 0.45, 0.53, 0.63, 0.76, 0.94, 1.15, 0.65,
                    0.34, 0.34, 0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25,
                    -0.40, -0.30, -0.05, 0.26, 0.63, 1.04, 1.47, 1.80, 2.13, 2.25,
                    -0.80, -0.70, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.20, 2.30,
                    0.35, 0.35, 0.39, 0.45, 0.53, 0.63, 0.76, 0.94, 1.15, 0.65,
                    0.34, 0.34, 0.46, 0.62, 0.83, 1.08, 1.37, 1.66, 1.85, 1.25,
                    -0.40, -0.30, -0.05, 0.26, 0.63, 1.04, 1.47, 1.80, 2.13, 2.25,
                    -0.80, -0.70, -0.38, 0.02, 0.49, 1.01, 1.48, 1.88, 2.20, 2.30 $
                    $THT1 THID=0., ENGNO=4., SCALE=1.,
                     N=11,
                     VKS=0.0,20.0,40.0,60.0,80.0,100.0,120.0,140.0,160.0,180.0,200.0,
                     THST=16480.,16600.,16735.,16893.,17098.,17400.,17707.,18029.,18378.,
                     18773.,19269.,
                     RDRG=0.0,693.,1386.,2080.,2773.,3466.,4160.,4901.,5649.,6412.,7210.,
                     TIDL=490.,370.,260.,155.,65.,-30.,-125.,-210.,-295.,-370.,-450.,
                     TREV=0.0,-3000.,-6000.,-7410.,-7190.,-6970.,-6780.,-6580.,-6400.,
                     -6210.,-6050. $
                    $MAIN INSEQ=6,3,7, EXSEQ=6,8 $
                    $LAND1 DFLP=50., HFOB=50., ROTATN=8., TBRK=2., TSP=2., TREV=2., APR=1.1,
                     DGTH=0.3, DGTD=0.15, RCOEF=0.1, BCOEF=0.3, GAMMA=-7.5, RS=12.,
                     ROTPT=0. $
                    $AERT1 ALPMX=18., GALMX=20., ACLMD=24. $
      responses:
        '200':
          $ref: '#/components/responses/DeckOk'
        '400':
          $ref: '#/components/responses/BadRequestDeck'
        '413':
          $ref: '#/components/responses/BodyTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/UnprocessableDeck'
        '500':
          $ref: '#/components/responses/InternalError'
        default:
          $ref: '#/components/responses/Refused'
        '503':
          $ref: '#/components/responses/Overloaded'

components:
  parameters:
    AircraftId:
      name: id
      in: path
      required: true
      description: An aircraft id, as `POST /v1/aircraft` returned it (32 lowercase hex digits), or the built-in `milstol-1973-sample`.
      schema:
        type: string
        minLength: 1
        maxLength: 100
        pattern: '^[^/]+$'
      examples:
        builtin:
          value: milstol-1973-sample
        stored:
          value: 82ebbfddf460dba646da9aeb0743de5f
    RequestId:
      name: X-Request-Id
      in: header
      required: false
      description: A caller's request id, echoed in the response and the server's log line when it is 1 to 128 characters of `A-Z a-z 0-9 . _ -`; otherwise the server makes one.
      schema:
        type: string
      example: checkout-7f3a.1
    IfNoneMatch:
      name: If-None-Match
      in: header
      required: false
      description: 'The ETag of the copy the client holds: `"<id>"`, the bare id, or `*`. A list of ETags or a weak (`W/`) one is not matched.'
      schema:
        type: string
      example: '"milstol-1973-sample"'

    ChartFormat:
      name: format
      in: query
      required: false
      description: '`json` or `csv`. Without it the `Accept` header decides (JSON unless it asks for `text/csv`). Any other value is `400 invalid-query`.'
      schema:
        type: string
        enum: [json, csv]
    ChartTable:
      name: table
      in: query
      required: false
      description: 'The CSV table: `points` (default), one row per curve point; `weight-limits`, one row per curve with its weight limits (the request must give a distance available). Only with CSV; any other value is `400 invalid-query`.'
      schema:
        type: string
        enum: [points, weight-limits]
        default: points
    ChartAccept:
      name: Accept
      in: header
      required: false
      description: '`text/csv` asks for CSV (unless `application/json` has a higher q value); anything else gets JSON (never a 406). `?format` overrides it.'
      schema:
        type: string
      example: text/csv
    ToldFormat:
      name: format
      in: query
      required: false
      description: '`json` or `text`. Without it the `Accept` header decides (JSON unless it asks for `text/plain`). Any other value is `400 invalid-query`.'
      schema:
        type: string
        enum: [json, text]
    ToldAccept:
      name: Accept
      in: header
      required: false
      description: '`text/plain` asks for the text card (unless `application/json` has a higher q value); anything else gets JSON (never a 406). `?format` overrides it.'
      schema:
        type: string
      example: text/plain
  examples:
    # Request examples that more than one operation shows. Every request
    # example names the file it is (x-source; on a /v1/aircraft/{id}/... route
    # the file without its aircraft_id), and the contract test holds it to it.
    Takeoff:
      summary: The report's sample case
      x-source: docs/examples/sample-takeoff.json
      value:
        aircraft_id: milstol-1973-sample
        conditions:
          weight_lb: 135000
          runway_altitude_ft: 2500
          atmosphere:
            day: hot
        rules:
          vmcg_kt: 65
          vmca_kt: 85
    TakeoffById:
      summary: The report's sample case, POST /v1/aircraft/milstol-1973-sample/...
      x-source: docs/examples/sample-conditions.json
      value:
        conditions:
          weight_lb: 135000
          runway_altitude_ft: 2500
          atmosphere:
            day: hot
        rules:
          vmcg_kt: 65
          vmca_kt: 85
    Landing:
      summary: The report's sample case
      x-source: docs/examples/sample-landing.json
      value:
        aircraft_id: milstol-1973-sample
        conditions:
          weight_lb: 135000
          runway_altitude_ft: 2500
          atmosphere:
            day: hot
        rules:
          flap_deg: 50
          max_sink_rate_fps: 12
    LandingById:
      summary: The report's sample case, POST /v1/aircraft/milstol-1973-sample/...
      x-source: docs/examples/sample-landing.json
      value:
        conditions:
          weight_lb: 135000
          runway_altitude_ft: 2500
          atmosphere:
            day: hot
        rules:
          flap_deg: 50
          max_sink_rate_fps: 12
  headers:
    X-Request-Id:
      description: The request's id, the caller's when valid, else 16 hex digits made by the server. The same id is in the server's log line for the request.
      required: true
      schema:
        type: string
        pattern: '^[A-Za-z0-9._-]{1,128}$'
    X-Request-Id-Mostly:
      description: The request's id as for every response; absent when the HTTP layer refused the request before any route ran (`http-400`).
      required: false
      schema:
        $ref: '#/components/headers/X-Request-Id/schema'
    ETag:
      description: '`"<id>"`: the aircraft id in quotes. A definition never changes under its id.'
      required: true
      schema:
        type: string
        pattern: '^"[^"]+"$'
      example: '"82ebbfddf460dba646da9aeb0743de5f"'
    Location:
      description: '`/v1/aircraft/<id>`, relative to the server.'
      required: true
      schema:
        type: string
        pattern: '^/v1/aircraft/[^/]+$'
      example: /v1/aircraft/82ebbfddf460dba646da9aeb0743de5f
    Cache-Control-Immutable:
      description: '`public, max-age=31536000, immutable`: the definition under an id never changes.'
      required: true
      schema:
        type: string
        const: public, max-age=31536000, immutable
    Cache-Control-No-Cache:
      description: '`no-cache`: revalidate; the document changes with the binary.'
      required: true
      schema:
        type: string
        const: no-cache
    X-Cache:
      description: '`hit` when the result came from the result cache, `miss` when it was solved for this request.'
      required: true
      schema:
        type: string
        enum: [hit, miss]
    X-Cache-Hits:
      description: How many of the grid's solves (one per case and phase) came from the result cache.
      required: true
      schema:
        type: string
        pattern: '^[0-9]+$'
      example: '2'
    Retry-After:
      description: Seconds to wait before retrying.
      required: true
      schema:
        type: string
        pattern: '^[0-9]+$'
      example: '1'
    Allow:
      description: The methods the path takes, e.g. `GET, POST`.
      required: true
      schema:
        type: string
      example: POST

    Content-Disposition:
      description: 'With CSV only: `attachment; filename="milstol-chart.csv"`.'
      required: false
      schema:
        type: string
        const: attachment; filename="milstol-chart.csv"
    X-Cache-Hits-Curves:
      description: How many of the chart's curves came from the result cache.
      required: true
      schema:
        type: string
        pattern: '^[0-9]+$'
      example: '2'
  responses:
    TakeoffOk:
      description: The takeoff, with the inputs echoed (defaults filled in). A run that could not be completed is still a 200; its `result.status` and `result.warnings` say why.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/TakeoffResponse'
          examples:
            sample:
              summary: The report's sample case
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                conditions: &sample-conditions-echo
                  atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway_altitude_ft: 2500.0
                  weight_lb: 135000.0
                rules: &takeoff-rules-echo
                  braking_delay_s: 2.0
                  braking_friction: 0.3
                  flap_deg: 25.0
                  liftoff_load_factor_increment: 0.1
                  liftoff_speed_ratio: 1.05
                  reaction_time_s: 1.0
                  rolling_friction: 0.1
                  rotation_rate_dps: 8.0
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
                result: &sample-takeoff-result
                  aborted_distance_ft: 2405.3691511150882
                  aborted_time_s: 34.26565417608607
                  balance_iterations: 4
                  balanced: true
                  balanced_field_length_ft: 2405.411716563509
                  continued_distance_ft: 2405.411716563509
                  continued_time_s: 28.21822757947501
                  liftoff: &sample-liftoff
                    alpha_deg: 19.75814418303905
                    cd: 1.2057085616743315
                    cl: 3.10163013396189
                    climb_rate_available_fpm: -439.84633927369043
                    speed_factor: 1.08
                    speed_reference: vmca
                  segments: &sample-takeoff-segments
                    ground_run_to_v1_ft: 1431.2955376721643
                    ground_run_to_v1_s: 21.667797072636333
                    rotation_ft: 380.39210894468056
                    rotation_s: 2.469768022879882
                    stop_from_v1_ft: 974.0736134429238
                    stop_from_v1_s: 12.597857103449742
                    v1_to_vr_ft: 593.7240699466639
                    v1_to_vr_s: 4.080662483958794
                  stall_iterations: 3
                  status: balanced
                  v1_kt: 82.49332030621737
                  vlof_kt: 91.80000000000001
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
                  vr_kt: 89.6621996033228
                  vstall_kt: 79.03852111696854
                  warnings: &sample-takeoff-warnings
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.830 DEG  VLO INCREASED TO 1.060 TIMES VMCAIR
                    severity: info
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.462 DEG  VLO INCREASED TO 1.070 TIMES VMCAIR
                    severity: info
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.106 DEG  VLO INCREASED TO 1.080 TIMES VMCAIR
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 79.55 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 83.25 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 82.45 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 82.49 KTS
                    severity: info
                  - code: FIELD_BALANCED
                    message: FIELD BALANCED IN 4 ITERATIONS
                    severity: info
            sample-with-history:
              summary: The sample case with "options":{"history":"conditions"}
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                conditions: *sample-conditions-echo
                rules: *takeoff-rules-echo
                result:
                  aborted_distance_ft: 2405.3691511150882
                  aborted_time_s: 34.26565417608607
                  balance_iterations: 4
                  balanced: true
                  balanced_field_length_ft: 2405.411716563509
                  continued_distance_ft: 2405.411716563509
                  continued_time_s: 28.21822757947501
                  history:
                    columns: [segment, iteration, integration_step, time_s, distance_ft, height_ft, airspeed_kt, rate_of_climb_fpm,
                      theta_deg, alpha_deg, gamma_deg, theta_dot_dps, normal_accel_fps2, tangential_accel_fps2, cl, cd,
                      lift_lb, drag_lb, thrust_lb, thrust_alpha_deg, throttle, altitude_ft, flap_deg, weight_lb]
                    rows:
                    - [2, 0, false, 0.0, 0.0, 0.0, 89.25, 0.0, 20.83017075063917, 20.83017075063917, 0.0, 0.0, 0.00018272019886584603,
                      -1.6117924309982148, 3.2571818097161094, 1.2791318241925094, 116618.57283995638, 45797.42136792232,
                      51693.57875390625, 20.83017075063917, 1.0, 2500.0, 25.0, 135000.0]
                    - [2, 0, false, 0.0, 0.0, 0.0, 90.1, 0.0, 20.46186350501038, 20.46186350501038, 0.0, 0.0, 0.00014875493781875106,
                      -1.5905284753343318, 3.2041608915626933, 1.2544540207448296, 116915.79019834263, 45773.445237745225,
                      51732.46440674999, 20.46186350501038, 1.0, 2500.0, 25.0, 135000.0]
                    - [2, 0, false, 0.0, 0.0, 0.0, 90.94999999999999, 0.0, 20.105956151257963, 20.105956151257963, 0.0,
                      0.0, 0.00011722325444324679, -1.5723444691230974, 3.1522912552596103, 1.2306726911985324, 117203.61738433117,
                      45756.9683587816, 51771.623923218765, 20.105956151257963, 1.0, 2500.0, 25.0, 135000.0]
                    - [1, 0, false, 0.0, 0.0, 0.0, 91.80000000000001, 0.0, 19.75814418303905, 19.75814418303905, 0.0,
                      0.0, 8.274046611791272e-05, -1.5384509687390804, 3.10163013396189, 1.2057085616743315, 117485.60071236256,
                      45670.6275520368, 51811.036116, 19.75814418303905, 1.0, 2500.0, 25.0, 135000.0]
                    - [3, 0, false, 0.0, 0.0, 0.0, 91.80000000000001, -439.84633927369043, 17.018092503442475, 19.729653439137806,
                      -2.7115609356953323, 0.0, 3.7461332559890216e-05, 0.0, 3.0982748425922866, 1.2041259759578495, 117358.50676334313,
                      45610.68132197416, 51811.036116, 19.729653439137806, 1.0, 2500.0, 25.0, 135000.0]
                    - [5, 0, false, -2.469768022879882, -380.39210894468056, 0.0, 89.6621996033228, 0.0, 0.0, 0.0, 0.0,
                      8.0, -25.629460809918786, 2.6842924159504657, 0.7599452840832022, 0.5637792821523882, 27460.62224437351,
                      20372.163918443097, 51712.40045180942, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [7, 0, false, -11.631132251757576, -1539.9731911310091, 0.0, 65.0, 0.0, 0.0, 0.0, 0.0, 8.0, -27.705037838401317,
                      4.5749943534797115, 0.9874236017392795, 0.6968003760295707, 18751.65002750576, 13232.574922582138,
                      50813.671875, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [9, 0, false, 11.150089480075208, 717.1223186123135, 0.0, 0.0, -0.0, 0.0, 0.0, -0.0, 0.0, -32.174049,
                      -9.535434818444443, -0.9502256944444445, 0.43690972222222224, -0.0, 0.0, 490.0, 0.0, 0.0, 2500.0,
                      25.0, 135000.0]
                    - [1, 1, false, 0.0, 0.0, 0.0, 91.80000000000001, 0.0, 19.75814418303905, 19.75814418303905, 0.0,
                      0.0, 8.274046611791272e-05, -1.5384509687390804, 3.10163013396189, 1.2057085616743315, 117485.60071236256,
                      45670.6275520368, 51811.036116, 19.75814418303905, 1.0, 2500.0, 25.0, 135000.0]
                    - [3, 1, false, 0.0, 0.0, 0.0, 91.80000000000001, -439.84633927369043, 17.018092503442475, 19.729653439137806,
                      -2.7115609356953323, 0.0, 3.7461332559890216e-05, 0.0, 3.0982748425922866, 1.2041259759578495, 117358.50676334313,
                      45610.68132197416, 51811.036116, 19.729653439137806, 1.0, 2500.0, 25.0, 135000.0]
                    - [5, 1, false, -2.469768022879882, -380.39210894468056, 0.0, 89.6621996033228, 0.0, 0.0, 0.0, 0.0,
                      8.0, -25.629460809918786, 2.6842924159504657, 0.7599452840832022, 0.5637792821523882, 27460.62224437351,
                      20372.163918443097, 51712.40045180942, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [7, 1, false, -5.549020577064808, -794.5888918417511, 0.0, 79.55159060032877, 0.0, 0.0, 0.0, 0.0,
                      8.0, -26.585994012940244, 3.501670621508776, 0.8242931928343209, 0.6031671828778524, 23447.077588930966,
                      17157.13275200672, 51277.58260214297, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [9, 1, false, 12.367870281198444, 931.0359931144802, 0.0, 0.0, -0.0, 0.0, 0.0, -0.0, 0.0, -32.174049,
                      -9.535434818444443, -0.9502256944444445, 0.43690972222222224, -0.0, 0.0, 490.0, 0.0, 0.0, 2500.0,
                      25.0, 135000.0]
                    - [1, 2, false, 0.0, 0.0, 0.0, 91.80000000000001, 0.0, 19.75814418303905, 19.75814418303905, 0.0,
                      0.0, 8.274046611791272e-05, -1.5384509687390804, 3.10163013396189, 1.2057085616743315, 117485.60071236256,
                      45670.6275520368, 51811.036116, 19.75814418303905, 1.0, 2500.0, 25.0, 135000.0]
                    - [3, 2, false, 0.0, 0.0, 0.0, 91.80000000000001, -439.84633927369043, 17.018092503442475, 19.729653439137806,
                      -2.7115609356953323, 0.0, 3.7461332559890216e-05, 0.0, 3.0982748425922866, 1.2041259759578495, 117358.50676334313,
                      45610.68132197416, 51811.036116, 19.729653439137806, 1.0, 2500.0, 25.0, 135000.0]
                    - [5, 2, false, -2.469768022879882, -380.39210894468056, 0.0, 89.6621996033228, 0.0, 0.0, 0.0, 0.0,
                      8.0, -25.629460809918786, 2.6842924159504657, 0.7599452840832022, 0.5637792821523882, 27460.62224437351,
                      20372.163918443097, 51712.40045180942, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [7, 2, false, -3.6846783420780342, -538.3291231801713, 0.0, 83.25199232911227, 0.0, 0.0, 0.0, 0.0,
                      8.0, -26.254155614676378, 3.2035546518850597, 0.79733970638205, 0.587870696128546, 24839.44768713096,
                      18313.87962546225, 51428.78566215355, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [9, 2, false, 12.656882440279288, 986.0269607261636, 0.0, 0.0, -0.0, 0.0, 0.0, -0.0, 0.0, -32.174049,
                      -9.535434818444443, -0.9502256944444445, 0.43690972222222224, -0.0, 0.0, 490.0, 0.0, 0.0, 2500.0,
                      25.0, 135000.0]
                    - [1, 3, false, 0.0, 0.0, 0.0, 91.80000000000001, 0.0, 19.75814418303905, 19.75814418303905, 0.0,
                      0.0, 8.274046611791272e-05, -1.5384509687390804, 3.10163013396189, 1.2057085616743315, 117485.60071236256,
                      45670.6275520368, 51811.036116, 19.75814418303905, 1.0, 2500.0, 25.0, 135000.0]
                    - [3, 3, false, 0.0, 0.0, 0.0, 91.80000000000001, -439.84633927369043, 17.018092503442475, 19.729653439137806,
                      -2.7115609356953323, 0.0, 3.7461332559890216e-05, 0.0, 3.0982748425922866, 1.2041259759578495, 117358.50676334313,
                      45610.68132197416, 51811.036116, 19.729653439137806, 1.0, 2500.0, 25.0, 135000.0]
                    - [5, 3, false, -2.469768022879882, -380.39210894468056, 0.0, 89.6621996033228, 0.0, 0.0, 0.0, 0.0,
                      8.0, -25.629460809918786, 2.6842924159504657, 0.7599452840832022, 0.5637792821523882, 27460.62224437351,
                      20372.163918443097, 51712.40045180942, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [7, 3, false, -4.102106289179484, -596.7093411465504, 0.0, 82.45180712327017, 0.0, 0.0, 0.0, 0.0,
                      8.0, -26.32769657124544, 3.2681634626442473, 0.8027926953502624, 0.591069783482955, 24530.875112481648,
                      18061.27425593447, 51394.97100630812, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [9, 3, false, 12.594632434983978, 973.4186004005849, 0.0, 0.0, -0.0, 0.0, 0.0, -0.0, 0.0, -32.174049,
                      -9.535434818444443, -0.9502256944444445, 0.43690972222222224, -0.0, 0.0, 490.0, 0.0, 0.0, 2500.0,
                      25.0, 135000.0]
                    - [1, 4, false, 0.0, 0.0, 0.0, 91.80000000000001, 0.0, 19.75814418303905, 19.75814418303905, 0.0,
                      0.0, 8.274046611791272e-05, -1.5384509687390804, 3.10163013396189, 1.2057085616743315, 117485.60071236256,
                      45670.6275520368, 51811.036116, 19.75814418303905, 1.0, 2500.0, 25.0, 135000.0]
                    - [3, 4, false, 0.0, 0.0, 0.0, 91.80000000000001, -439.84633927369043, 17.018092503442475, 19.729653439137806,
                      -2.7115609356953323, 0.0, 3.7461332559890216e-05, 0.0, 3.0982748425922866, 1.2041259759578495, 117358.50676334313,
                      45610.68132197416, 51811.036116, 19.729653439137806, 1.0, 2500.0, 25.0, 135000.0]
                    - [5, 4, false, -2.469768022879882, -380.39210894468056, 0.0, 89.6621996033228, 0.0, 0.0, 0.0, 0.0,
                      8.0, -25.629460809918786, 2.6842924159504657, 0.7599452840832022, 0.5637792821523882, 27460.62224437351,
                      20372.163918443097, 51712.40045180942, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [7, 4, false, -4.080662483958794, -593.7240699466639, 0.0, 82.49332030621737, 0.0, 0.0, 0.0, 0.0,
                      8.0, -26.3239054189805, 3.2648138575253403, 0.8025049773491411, 0.5909025182519585, 24546.782515238647,
                      18074.34970827248, 51396.71532086709, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    - [9, 4, false, 12.597857103449742, 974.0736134429238, 0.0, 0.0, -0.0, 0.0, 0.0, -0.0, 0.0, -32.174049,
                      -9.535434818444443, -0.9502256944444445, 0.43690972222222224, -0.0, 0.0, 490.0, 0.0, 0.0, 2500.0,
                      25.0, 135000.0]
                    - [11, 4, false, 21.667797072636333, 1431.2955376721643, 0.0, 82.49332030621737, 0.0, 0.0, 0.0, 0.0,
                      0.0, -22.294034273378887, 7.103886824662949, 1.3553104953048905, 0.5861717203615724, 41455.832559148825,
                      17929.645475630274, 68528.95376115612, 0.0, 1.0, 2500.0, 25.0, 135000.0]
                    segments:
                      '1': liftoff alpha
                      '10': V=0 to V1 integration step
                      '11': conditions after the ground run to V1
                      '2': VLO increased to avoid ground contact
                      '3': R/C available at liftoff, one engine out
                      '4': VLO to VR integration step
                      '5': conditions after VLO to VR
                      '6': VR to V1 integration step
                      '7': conditions after VR to V1
                      '8': V1 to stop integration step
                      '9': conditions after V1 to stop
                  liftoff: *sample-liftoff
                  segments: *sample-takeoff-segments
                  stall_iterations: 3
                  status: balanced
                  v1_kt: 82.49332030621737
                  vlof_kt: 91.80000000000001
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
                  vr_kt: 89.6621996033228
                  vstall_kt: 79.03852111696854
                  warnings: *sample-takeoff-warnings
    LandingOk:
      description: The landing, with the inputs echoed (defaults filled in). A run that could not be completed is still a 200; its `result.status` and `result.warnings` say why.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/LandingResponse'
          examples:
            sample:
              summary: The report's sample case
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                conditions: *sample-conditions-echo
                rules: &landing-rules-echo
                  approach_speed_ratio: 1.1
                  brake_delay_s: 2.0
                  braking_friction: 0.3
                  dumper_delay_s: 2.0
                  flap_deg: 50.0
                  glide_slope_deg: -7.5
                  max_sink_rate_fps: 12.0
                  obstacle_height_ft: 50.0
                  obstacle_load_factor_increment: 0.3
                  reverse_delay_s: 2.0
                  rolling_friction: 0.1
                  rotation_rate_dps: 8.0
                  touchdown_load_factor_increment: 0.15
                  vmca_kt: 0.0
                  vmcg_kt: 0.0
                result: &sample-landing-result
                  air_distance_ft: 546.6477330452831
                  air_time_s: 4.166666666666667
                  approach_speed_factor: 1.140175425099138
                  approach_speed_kt: 78.04686751771374
                  glide_slope_deg: -5.226107410072868
                  ground_distance_ft: 746.9708775534718
                  ground_time_s: 11.071013207747773
                  obstacle:
                    alpha_deg: 9.60308632494194
                    climb_rate_available_fpm: -1563.918137932239
                  segments:
                    braking_distance_ft: 676.1938228097647
                    braking_time_s: 10.526856345594743
                    nosedown_distance_ft: 70.77705474370715
                    nosedown_speed_kt: 76.08565876123315
                    nosedown_time_s: 0.5441568621530305
                  stall_iterations: 4
                  stall_speed_kt: 68.45163103820413
                  status: ok
                  total_distance_ft: 1293.618610598755
                  total_time_s: 15.23767987441444
                  touchdown:
                    alpha_deg: 9.57940008596209
                    climb_rate_available_fpm: -1562.3964717866647
                    sink_rate_fpm: -720.0
                    theta_deg: 4.3532926758892225
                    throttle: 0.9336924197436063
                  warnings:
                  - code: GAMMA_RESET
                    message: MAXIMUM RATE-OF-SINK EXCEEDED. GAMMA RESET TO -5.226 DEG
                    severity: info
                  - code: LIFT_DUMPERS_DEPLOYED
                    message: LIFT DUMPERS DEPLOYED
                    severity: info
                  - code: BRAKES_ON
                    message: BRAKES ON
                    severity: info
                  - code: REVERSE_THRUST_ON
                    message: REVERSE THRUST ON
                    severity: info
    MatrixOk:
      description: Every case of the grid.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache-Hits:
          $ref: '#/components/headers/X-Cache-Hits'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/MatrixResponse'
          examples:
            sample:
              summary: Two weights, takeoff and landing (135000 lb came from the cache)
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                count: 2
                landing_rules: *landing-rules-echo
                takeoff_rules: *takeoff-rules-echo
                cases:
                - atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway_altitude_ft: 2500.0
                  weight_lb: 125000.0
                  takeoff:
                    aborted_distance_ft: 2015.714181779548
                    aborted_time_s: 30.23750491571741
                    balance_iterations: 3
                    balanced: true
                    balanced_field_length_ft: 2016.7362034390603
                    continued_distance_ft: 2016.7362034390603
                    continued_time_s: 24.44814262255232
                    liftoff:
                      alpha_deg: 18.87390178075998
                      cd: 1.174549265103062
                      cl: 3.024225777548629
                      climb_rate_available_fpm: -174.18632407933916
                      speed_factor: 1.05
                      speed_reference: vmca
                    segments:
                      ground_run_to_v1_ft: 1132.1418064592303
                      ground_run_to_v1_s: 18.223842659926305
                      rotation_ft: 350.93334310965867
                      rotation_s: 2.3592377225949983
                      stop_from_v1_ft: 883.5723753203176
                      stop_from_v1_s: 12.013662255791104
                      v1_to_vr_ft: 533.6610538701713
                      v1_to_vr_s: 3.865062240031018
                    stall_iterations: 4
                    status: balanced
                    v1_kt: 77.24958912578757
                    vlof_kt: 89.25
                    vmca_kt: 85.0
                    vmcg_kt: 65.0
                    vr_kt: 86.05118649086427
                    vstall_kt: 74.54423925519208
                    warnings:
                    - code: FIELD_NOT_BALANCED
                      message: FIELD NOT BALANCED     NEW V1 SPEED = 75.14 KTS
                      severity: info
                    - code: FIELD_NOT_BALANCED
                      message: FIELD NOT BALANCED     NEW V1 SPEED = 77.56 KTS
                      severity: info
                    - code: FIELD_NOT_BALANCED
                      message: FIELD NOT BALANCED     NEW V1 SPEED = 77.25 KTS
                      severity: info
                    - code: FIELD_BALANCED
                      message: FIELD BALANCED IN 3 ITERATIONS
                      severity: info
                  landing:
                    air_distance_ft: 516.6977276547653
                    air_time_s: 4.166666666666667
                    approach_speed_factor: 1.140175425099138
                    approach_speed_kt: 73.80729383556327
                    glide_slope_deg: -5.527209923222768
                    ground_distance_ft: 657.8084424999378
                    ground_time_s: 10.385688788609839
                    obstacle:
                      alpha_deg: 10.532622204272744
                      climb_rate_available_fpm: -1369.753830356621
                    segments:
                      braking_distance_ft: 581.2751460462097
                      braking_time_s: 9.762995479985086
                      nosedown_distance_ft: 76.53329645372814
                      nosedown_speed_kt: 71.04521061468621
                      nosedown_time_s: 0.6226933086247516
                    stall_iterations: 4
                    stall_speed_kt: 64.73327894183103
                    status: ok
                    total_distance_ft: 1174.506170154703
                    total_time_s: 14.552355455276505
                    touchdown:
                      alpha_deg: 10.508652626983773
                      climb_rate_available_fpm: -1368.2196749500865
                      sink_rate_fpm: -720.0000000000001
                      theta_deg: 4.981442703761005
                      throttle: 0.8510493076431737
                    warnings:
                    - code: GAMMA_RESET
                      message: MAXIMUM RATE-OF-SINK EXCEEDED. GAMMA RESET TO -5.527 DEG
                      severity: info
                    - code: LIFT_DUMPERS_DEPLOYED
                      message: LIFT DUMPERS DEPLOYED
                      severity: info
                    - code: BRAKES_ON
                      message: BRAKES ON
                      severity: info
                    - code: REVERSE_THRUST_ON
                      message: REVERSE THRUST ON
                      severity: info
                - atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway_altitude_ft: 2500.0
                  weight_lb: 135000.0
                  takeoff: *sample-takeoff-result
                  landing: *sample-landing-result

    TakeoffWeightLimitOk:
      description: The field-limited takeoff weight, with the inputs echoed (defaults filled in) and the takeoff at the weight found. A search that ends without a weight (`none_fits`, or the deadline before any weight fitted) is still a 200, without `result`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/TakeoffWeightLimitResponse'
          examples:
            sample:
              summary: The sample aircraft on a 2500 ft runway at 2500 ft on a hot day
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                conditions: &sample-site-echo
                  atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway_altitude_ft: 2500.0
                max_weight_lb: 200000.0
                min_weight_lb: 100000.0
                result:
                  aborted_distance_ft: 2499.9473738198194
                  aborted_time_s: 35.123685319615504
                  balance_iterations: 4
                  balanced: true
                  balanced_field_length_ft: 2499.99973404027
                  continued_distance_ft: 2499.99973404027
                  continued_time_s: 29.018168470086767
                  liftoff:
                    alpha_deg: 19.72197625636172
                    cd: 1.1973979386038878
                    cl: 3.0878318223650663
                    climb_rate_available_fpm: -476.90610113094334
                    speed_factor: 1.09
                    speed_reference: vmca
                  segments:
                    ground_run_to_v1_ft: 1502.5327232321656
                    ground_run_to_v1_s: 22.391635602641365
                    rotation_ft: 383.6396625401713
                    rotation_s: 2.4652470320452164
                    stop_from_v1_ft: 997.4146505876538
                    stop_from_v1_s: 12.732049716974135
                    v1_to_vr_ft: 613.8273482679333
                    v1_to_vr_s: 4.161285835400186
                  stall_iterations: 3
                  status: balanced
                  v1_kt: 83.82710923658621
                  vlof_kt: 92.65
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
                  vr_kt: 90.7197633390105
                  vstall_kt: 79.76175287309812
                  warnings:
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 21.161 DEG  VLO INCREASED TO 1.060 TIMES VMCAIR
                    severity: info
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.783 DEG  VLO INCREASED TO 1.070 TIMES VMCAIR
                    severity: info
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.419 DEG  VLO INCREASED TO 1.080 TIMES VMCAIR
                    severity: info
                  - code: VLO_INCREASED
                    message: AIRPLANE LIFTS OFF AT ALPHA = 20.067 DEG  VLO INCREASED TO 1.090 TIMES VMCAIR
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 80.71 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 84.74 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 83.78 KTS
                    severity: info
                  - code: FIELD_NOT_BALANCED
                    message: FIELD NOT BALANCED     NEW V1 SPEED = 83.83 KTS
                    severity: info
                  - code: FIELD_BALANCED
                    message: FIELD BALANCED IN 4 ITERATIONS
                    severity: info
                rules: *takeoff-rules-echo
                runway_length_available_ft: 2500.0
                weight_limit: &takeoff-weight-limit
                  balanced_field_length_ft: 2499.99973404027
                  binding_constraint: field_length
                  binding_limits: [field_length]
                  distance_jumps: false
                  margin_ft: 0.00026595972985887784
                  next_balanced_field_length_ft: 2500.737507963835
                  next_weight_lb: 136661.80044929252
                  runway_length_available_ft: 2500.0
                  solver_runs: 13
                  status: found
                  weight_lb: 136635.95475782844
                weight_tolerance_lb: 1.0
    LandingWeightLimitOk:
      description: The field-limited landing weight, with the inputs echoed (defaults filled in) and the landing at the weight found (absent with `none_fits`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/LandingWeightLimitResponse'
          examples:
            sample:
              summary: The sample aircraft with 1400 ft to land in at 2500 ft on a hot day
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                conditions: *sample-site-echo
                landing_distance_available_ft: 1400.0
                max_weight_lb: 200000.0
                min_weight_lb: 100000.0
                result:
                  air_distance_ft: 581.3000007813519
                  air_time_s: 4.166666666666667
                  approach_speed_factor: 1.140175425099138
                  approach_speed_kt: 82.95446314336805
                  glide_slope_deg: -4.916145176918838
                  ground_distance_ft: 818.6288711860041
                  ground_time_s: 11.589313682886207
                  obstacle:
                    alpha_deg: 8.586133320123736
                    climb_rate_available_fpm: -1779.95570550879
                  segments:
                    braking_distance_ft: 755.395673051726
                    braking_time_s: 11.13352623767918
                    nosedown_distance_ft: 63.23319813427806
                    nosedown_speed_kt: 80.77584868601896
                    nosedown_time_s: 0.4557874452070281
                  stall_iterations: 4
                  stall_speed_kt: 72.75587713720033
                  status: ok
                  total_distance_ft: 1399.928871967356
                  total_time_s: 15.755980349552875
                  touchdown:
                    alpha_deg: 8.56283566690071
                    climb_rate_available_fpm: -1778.420192189045
                    sink_rate_fpm: -720.0
                    theta_deg: 3.646690489981872
                    throttle: 1.0338559392876854
                  warnings:
                  - code: GAMMA_RESET
                    message: MAXIMUM RATE-OF-SINK EXCEEDED. GAMMA RESET TO -4.916 DEG
                    severity: info
                  - code: THROTTLE_ABOVE_MAX
                    message: THROTTLE GREATER THAN MAXIMUM POWER (segment 1, throttle 1.034)
                    severity: warning
                  - code: THROTTLE_ABOVE_MAX
                    message: THROTTLE GREATER THAN MAXIMUM POWER (segment 3, throttle 1.035)
                    severity: warning
                  - code: THROTTLE_ABOVE_MAX
                    message: THROTTLE GREATER THAN MAXIMUM POWER (segment 5, throttle 1.034)
                    severity: warning
                  - code: LIFT_DUMPERS_DEPLOYED
                    message: LIFT DUMPERS DEPLOYED
                    severity: info
                  - code: BRAKES_ON
                    message: BRAKES ON
                    severity: info
                  - code: REVERSE_THRUST_ON
                    message: REVERSE THRUST ON
                    severity: info
                rules: *landing-rules-echo
                weight_limit: &landing-weight-limit
                  binding_constraint: field_length
                  binding_limits: [field_length]
                  distance_jumps: false
                  landing_distance_available_ft: 1400.0
                  margin_ft: 0.07112803264408285
                  next_total_distance_ft: 1683.6468200688923
                  next_weight_lb: 173179.36800404915
                  solver_runs: 7
                  status: found
                  total_distance_ft: 1399.928871967356
                  weight_lb: 146737.6209536789
                weight_tolerance_lb: 1.0
    TakeoffSensitivitiesOk:
      description: The derivatives of the balanced field length, with the inputs echoed (defaults filled in).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/TakeoffSensitivitiesResponse'
          examples:
            sample:
              summary: The report's sample case, where 1% raises of the liftoff speed lie close to 135000 lb, 2500 ft and the hot day's temperature
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                base:
                  balanced_field_length_ft: 2405.411716563509
                  status: balanced
                  valid: true
                conditions: *sample-conditions-echo
                rules: *takeoff-rules-echo
                sensitivities:
                  headwind:
                    ft_per_kt: -56.58358505722299
                    jump_ft: 0.0
                    note: ''
                    scheme: forward
                    spans_jump: false
                    step_kt: 2.0
                    valid: true
                  runway_altitude:
                    ft_per_1000_ft: null
                    jump_ft: 0.0
                    note: 'discrete changes on both sides within the step: use a smaller step'
                    scheme: central
                    spans_jump: true
                    step_ft: 500.0
                    valid: false
                  temperature:
                    ft_per_deg_F: -0.011543599526794424
                    jump_ft: 47.26586001337682
                    note: a 1% raise of the liftoff speed lies between 88.25 and 93.25 deg F (+47.3 ft); the slope is the forward difference
                    scheme: forward
                    spans_jump: true
                    step_deg_F: 5.0
                    valid: true
                  weight:
                    ft_per_1000_lb: 27.31418339962238
                    jump_ft: 46.374100524468304
                    note: a 1% raise of the liftoff speed lies between 134000 and 135000 lb (+46.4 ft); the slope is the forward difference
                    scheme: forward
                    spans_jump: true
                    step_lb: 1000.0
                    valid: true
                solver_runs: 10
                steps:
                  headwind_kt: 2.0
                  runway_altitude_ft: 500.0
                  runway_slope_percent: 0.5
                  temperature_F: 5.0
                  weight_lb: 1000.0
                  wind_speed_kt: 2.0
    LandingSensitivitiesOk:
      description: The derivatives of the total landing distance, with the inputs echoed (defaults filled in).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/LandingSensitivitiesResponse'
          examples:
            sample:
              summary: The report's sample case
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                base:
                  status: ok
                  total_distance_ft: 1293.618610598755
                  valid: true
                conditions: *sample-conditions-echo
                rules: *landing-rules-echo
                sensitivities:
                  headwind:
                    ft_per_kt: -20.179348673389086
                    jump_ft: 0.0
                    note: ''
                    scheme: forward
                    spans_jump: false
                    step_kt: 2.0
                    valid: true
                  runway_altitude:
                    ft_per_1000_ft: 25.81842769219952
                    jump_ft: 0.0
                    note: ''
                    scheme: central
                    spans_jump: false
                    step_ft: 500.0
                    valid: true
                  temperature:
                    ft_per_deg_F: 1.571594230553592
                    jump_ft: 0.0
                    note: ''
                    scheme: central
                    spans_jump: false
                    step_deg_F: 5.0
                    valid: true
                  weight:
                    ft_per_1000_lb: 9.049027987962972
                    jump_ft: 0.0
                    note: ''
                    scheme: central
                    spans_jump: false
                    step_lb: 1000.0
                    valid: true
                solver_runs: 10
                steps:
                  headwind_kt: 2.0
                  runway_altitude_ft: 500.0
                  runway_slope_percent: 0.5
                  temperature_F: 5.0
                  weight_lb: 1000.0
                  wind_speed_kt: 2.0
    ChartsOk:
      description: The curves, as JSON or (`?format=csv`, `Accept:` `text/csv`) as CSV.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache-Hits:
          $ref: '#/components/headers/X-Cache-Hits-Curves'
        Content-Disposition:
          $ref: '#/components/headers/Content-Disposition'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/ChartsResponse'
          examples:
            sample:
              summary: docs/examples/sample-charts.json
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                curves:
                - atmosphere:
                    day: hot
                  landing_weight_limit:
                    binding_constraint: field_length
                    binding_limits: [field_length]
                    distance_jumps: false
                    landing_distance_available_ft: 1400.0
                    margin_ft: 0.15643043590944217
                    next_total_distance_ft: 1402.929416752842
                    next_weight_lb: 154958.78864832953
                    solver_runs: 6
                    status: found
                    total_distance_ft: 1399.8435695640906
                    weight_lb: 154610.76924181182
                  points:
                  - landing:
                      air_distance_ft: 497.9847278004774
                      approach_speed_kt: 71.15950954137188
                      ground_distance_ft: 620.5206100251467
                      status: ok
                      total_distance_ft: 1118.505337825624
                    takeoff:
                      aborted_distance_ft: 2021.7303319329758
                      balanced_field_length_ft: 2021.7303319329758
                      continued_distance_ft: 2020.704842985504
                      status: balanced
                      v1_kt: 77.87568920337316
                      vlof_kt: 89.25
                      vr_kt: 86.39915870085763
                    weight_lb: 125000.0
                  - landing:
                      air_distance_ft: 526.8926806840159
                      approach_speed_kt: 75.25020330070963
                      ground_distance_ft: 704.5955699710913
                      status: ok
                      total_distance_ft: 1231.488250655107
                    takeoff:
                      aborted_distance_ft: 2268.242467733743
                      balanced_field_length_ft: 2268.272015482851
                      continued_distance_ft: 2268.272015482851
                      status: balanced
                      v1_kt: 80.07558926306787
                      vlof_kt: 89.25
                      vr_kt: 87.11069021593244
                    weight_lb: 135000.0
                  runway_altitude_ft: 0.0
                  takeoff_weight_limit:
                    balanced_field_length_ft: 2499.999802398107
                    binding_constraint: field_length
                    binding_limits: [field_length]
                    distance_jumps: false
                    margin_ft: 0.00019760189297812758
                    next_balanced_field_length_ft: 2511.0103403484654
                    next_weight_lb: 140372.4538087861
                    runway_length_available_ft: 2500.0
                    solver_runs: 9
                    status: found
                    weight_lb: 139970.00647260994
                - atmosphere:
                    day: hot
                  landing_weight_limit: *landing-weight-limit
                  points:
                  - landing:
                      air_distance_ft: 516.6977276547653
                      approach_speed_kt: 73.80729383556327
                      ground_distance_ft: 657.8084424999378
                      status: ok
                      total_distance_ft: 1174.506170154703
                    takeoff:
                      aborted_distance_ft: 2015.714181779548
                      balanced_field_length_ft: 2016.7362034390603
                      continued_distance_ft: 2016.7362034390603
                      status: balanced
                      v1_kt: 77.24958912578757
                      vlof_kt: 89.25
                      vr_kt: 86.05118649086427
                    weight_lb: 125000.0
                  - landing:
                      air_distance_ft: 546.6477330452831
                      approach_speed_kt: 78.04686751771374
                      ground_distance_ft: 746.9708775534718
                      status: ok
                      total_distance_ft: 1293.618610598755
                    takeoff:
                      aborted_distance_ft: 2405.3691511150882
                      balanced_field_length_ft: 2405.411716563509
                      continued_distance_ft: 2405.411716563509
                      status: balanced
                      v1_kt: 82.49332030621737
                      vlof_kt: 91.80000000000001
                      vr_kt: 89.6621996033228
                    weight_lb: 135000.0
                  runway_altitude_ft: 2500.0
                  takeoff_weight_limit: *takeoff-weight-limit
                headwind_kt: 0.0
                landing_distance_available_ft: 1400.0
                landing_rules: *landing-rules-echo
                max_weight_lb: 200000.0
                min_weight_lb: 100000.0
                runway_length_available_ft: 2500.0
                takeoff_rules: *takeoff-rules-echo
        text/csv:
          schema:
            type: string
            description: |
              RFC 4180 (`text/csv; charset=utf-8; header=present`): lines end with
              CRLF, the first is the header, a field with a comma, quote or line
              break is quoted. Numbers are written as the JSON writes them (every
              digit); a phase not asked, or a figure the JSON has as null, is an
              empty cell; `temperature_F` is the user temperature of a
              `"day":"temperature"` atmosphere, empty for the others.

              Points (default): `runway_altitude_ft, day, temperature_F, weight_lb,
              takeoff_status, balanced_field_length_ft, v1_kt, vr_kt, vlof_kt,
              landing_status, total_landing_distance_ft, approach_speed_kt`, a row
              per curve point in the JSON's order.

              `?table=weight-limits`: `runway_altitude_ft, day, temperature_F,
              takeoff_limit_status, takeoff_weight_lb, takeoff_binding_constraint,
              landing_limit_status, landing_weight_lb, landing_binding_constraint`,
              a row per curve.
          examples:
            points:
              summary: POST /v1/charts?format=csv with docs/examples/sample-charts.json (lines end with CRLF)
              value: |
                runway_altitude_ft,day,temperature_F,weight_lb,takeoff_status,balanced_field_length_ft,v1_kt,vr_kt,vlof_kt,landing_status,total_landing_distance_ft,approach_speed_kt
                0.0,hot,,125000.0,balanced,2021.7303319329758,77.87568920337316,86.39915870085763,89.25,ok,1118.505337825624,71.15950954137188
                0.0,hot,,135000.0,balanced,2268.272015482851,80.07558926306787,87.11069021593244,89.25,ok,1231.488250655107,75.25020330070963
                2500.0,hot,,125000.0,balanced,2016.7362034390603,77.24958912578757,86.05118649086427,89.25,ok,1174.506170154703,73.80729383556327
                2500.0,hot,,135000.0,balanced,2405.411716563509,82.49332030621737,89.6621996033228,91.80000000000001,ok,1293.618610598755,78.04686751771374
            weight-limits:
              summary: POST /v1/charts?format=csv&table=weight-limits with docs/examples/sample-charts.json (lines end with CRLF)
              value: |
                runway_altitude_ft,day,temperature_F,takeoff_limit_status,takeoff_weight_lb,takeoff_binding_constraint,landing_limit_status,landing_weight_lb,landing_binding_constraint
                0.0,hot,,found,139970.00647260994,field_length,found,154610.76924181182,field_length
                2500.0,hot,,found,136635.95475782844,field_length,found,146737.6209536789,field_length
    DeckOk:
      description: Every run of the deck, in deck order.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/DeckResponse'
          examples:
            sample:
              value:
                engine_id: GE 13-F28 ENGINE
                runs:
                - aircraft_id: 220d603c76ae41ba4577d0bd208d9b2d
                  cases:
                  - atmosphere:
                      day: hot
                    headwind_kt: 0.0
                    runway_altitude_ft: 2500.0
                    takeoff: *sample-takeoff-result
                    weight_lb: 135000.0
                  kind: takeoff
                  line: 1
                  takeoff_rules: *takeoff-rules-echo
                - aircraft_id: 743f557852f7d0b91183f2163a125d58
                  cases:
                  - atmosphere:
                      day: hot
                    headwind_kt: 0.0
                    landing: *sample-landing-result
                    runway_altitude_ft: 2500.0
                    weight_lb: 135000.0
                  kind: landing
                  landing_rules: *landing-rules-echo
                  line: 56
                titles: [SAMPLE CASE, FOR AN EXTERNALLY BLOWN FLAP CONFIGURATION]
    ToldOk:
      description: The card with the inputs echoed (defaults filled in), as JSON or (`?format=text`, `Accept:` `text/plain`) as text. A card whose runs failed, or that has no decision speed, is still a 200 that says so in `card.status`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/ToldResponse'
          examples:
            sample:
              summary: docs/examples/sample-told.json
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                card:
                  equation_evaluations: 6233
                  landing:
                    against_declared_lda: false
                    air_distance:
                      card_ft: 550.0
                      ft: 546.6477330452831
                    approach_speed:
                      card_kt: 79.0
                      kt: 78.04686751771374
                    go_around_climb_rate_obstacle_fpm: -1563.918137932239
                    go_around_climb_rate_touchdown_fpm: -1562.3964717866647
                    ground_distance:
                      card_ft: 750.0
                      ft: 746.9708775534718
                    status: ok
                    total_check:
                      available_ft: 2500.0
                      fits: true
                      required_ft: 1293.618610598755
                    total_distance:
                      card_ft: 1300.0
                      ft: 1293.618610598755
                    touchdown_speed:
                      card_kt: 78.0
                      kt: 78.04686751771374
                    weight_lb: 135000.0
                  runway:
                    braking_friction: 0.3
                    braking_source: rules
                    declared_distances:
                      accelerate_stop_distance_available_ft: 2500.0
                      takeoff_distance_available_ft: 2500.0
                      takeoff_run_available_ft: 2500.0
                    headwind_is_true: false
                    headwind_used_kt: 0.0
                    pressure_altitude_ft: 2500.0
                    slope_percent: 0.0
                    temperature_F: 93.2487961857309
                    wet: false
                    wet_braking_curve: false
                  status: ok
                  takeoff:
                    acceleration_check:
                      distance:
                        card_ft: 1070.0
                        ft: 1067.5778808968955
                      speed_kt: 70.0
                      time_s: 18.841737761828217
                    all_engines_ground_run:
                      card_ft: 1960.0
                      ft: 1954.5919550960632
                    all_engines_to_screen:
                      card_ft: 2710.0
                      ft: 2701.963347923319
                    brake_energy:
                      speed: null
                      status: not_given
                    climb_out_speed:
                      card_kt: 98.0
                      kt: 97.7355766566726
                    critical_engine_failure_speed:
                      card_kt: 82.0
                      kt: 82.49332030621737
                    critical_field_length:
                      card_ft: 2410.0
                      ft: 2405.411716563509
                    critical_field_length_check:
                      available_ft: 2500.0
                      fits: true
                      required_ft: 2405.411716563509
                    decision:
                      lower:
                        card_kt: 80.0
                        kt: 79.93365319100943
                      lower_set_by: minimum_go_speed
                      s1:
                        card_kt: 84.0
                        kt: 84.39658404396438
                      shortfall_kt: 0.0
                      status: exists
                      upper:
                        card_kt: 84.0
                        kt: 84.39658404396438
                      upper_set_by: refusal_speed
                    engine_out_climb:
                      climb_rate_fpm: -439.84633927369043
                      climbs: false
                      gradient_percent: -4.736102994899884
                      speed_kt: 91.80000000000001
                    engine_out_to_liftoff:
                      card_ft: 2330.0
                      ft: 2328.2501286392844
                    liftoff_speed:
                      card_kt: 92.0
                      kt: 91.80000000000001
                    minimum_go:
                      available_ft: 2500.0
                      go_distance_ft: 2500.0000382809926
                      speed:
                        card_kt: 80.0
                        kt: 79.93365319100943
                      status: found
                      to_screen: false
                    reference_zero: null
                    refusal:
                      accelerate_stop_distance_ft: 2499.996679849774
                      available_ft: 2500.0
                      speed:
                        card_kt: 84.0
                        kt: 84.39658404396438
                      status: found
                      stop_time_s: 12.746112612012308
                    rotation_speed:
                      card_kt: 90.0
                      kt: 89.6621996033228
                    screen_height_ft: 50.0
                    status: balanced
                    tire_speed: null
                    vmca:
                      card_kt: 85.0
                      kt: 85.0
                    vmcg:
                      card_kt: 65.0
                      kt: 65.0
                  warnings:
                  - code: SCREEN_NOT_REACHED
                    message: the climb did not reach 50.0 FT (it sank back to the runway)
                    severity: warning
                  weight_lb: 135000.0
                conditions:
                  atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway:
                    distances:
                      clearway_ft: 0.0
                      stopway_ft: 0.0
                      takeoff_run_available_ft: 2500.0
                    slope_percent: 0.0
                  runway_altitude_ft: 2500.0
                  weight_lb: 135000.0
                go_to_screen: false
                landing_rules:
                  approach_speed_ratio: 1.1
                  brake_delay_s: 2.0
                  braking_friction: 0.3
                  dumper_delay_s: 2.0
                  flap_deg: 50.0
                  glide_slope_deg: -7.5
                  max_sink_rate_fps: 12.0
                  obstacle_height_ft: 50.0
                  obstacle_load_factor_increment: 0.3
                  reverse_delay_s: 2.0
                  rolling_friction: 0.1
                  rotation_rate_dps: 8.0
                  touchdown_load_factor_increment: 0.15
                  vmca_kt: 0.0
                  vmcg_kt: 0.0
                takeoff_rules:
                  braking_delay_s: 2.0
                  braking_friction: 0.3
                  flap_deg: 25.0
                  liftoff_load_factor_increment: 0.1
                  liftoff_speed_ratio: 1.05
                  reaction_time_s: 1.0
                  rolling_friction: 0.1
                  rotation_rate_dps: 8.0
                  screen_height_ft: 50.0
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
        text/plain:
          schema:
            type: string
            description: |
              The card in 72 columns (`text/plain; charset=utf-8`), plain ASCII but
              for the aircraft's name: the inputs it is for (weight, pressure
              altitude, temperature, declared distances, slope, braking, wind), the
              takeoff (S1 and its window, refusal, minimum go and brake-energy
              speeds, critical field length against TORA, VMCG/VMCA, VR, VLOF,
              climb-out speed, acceleration check, engine-out climb, the
              all-engines distances, reference zero, tire speed), the landing,
              the warnings, and a footnote on units and rounding. Each figure is
              the JSON's `card_kt` or `card_ft`; a figure the card does not have is
              `--`.
          examples:
            sample:
              summary: docs/examples/sample-told.json as text
              value: |
                MILSTOL TOLD CARD                          military rules (milstol-1973)
                AIRCRAFT  GE 13-F28 engine sample case, externally blown flap
                          id milstol-1973-sample
                WEIGHT    135,000 lb    PRESSURE ALT 2,500 ft    OAT 93 F (hot day)
                RUNWAY    TORA 2,500 ft   TODA 2,500 ft   ASDA 2,500 ft   LDA --
                          slope +0.0 %   braking 0.30 (rules)
                WIND      headwind used +0.0 kt
                ========================================================================
                TAKEOFF                                         card: OK   run: BALANCED
                  S1 DECISION SPEED           84 KT  by refusal speed; window 80-84
                  REFUSAL SPEED               84 KT  stop 2,500 / ASDA 2,500 ft
                  MINIMUM GO SPEED            80 KT  go 2,500 / TORA 2,500 ft
                  BRAKE ENERGY SPEED (VB)        --  no brake limit given
                  CRITICAL FIELD LENGTH    2,410 FT  fits TORA 2,500 ft
                  CRIT ENG FAILURE SPEED      82 KT  V1 of the CFL
                  VMCG / VMCA            65 / 85 KT
                  ROTATION (VR)               90 KT
                  LIFTOFF (VLOF)              92 KT  engine out
                  CLIMB-OUT SPEED             98 KT  all engines at 50 ft
                  ACCELERATION CHECK          70 KT  at 1,070 FT, 18.8 s
                  ENGINE-OUT CLIMB          -4.74 %  -440 ft/min; DOES NOT CLIMB
                  ALL ENGINES GROUND RUN   1,960 FT
                  ALL ENGINES TO 50 ft     2,710 FT
                  ENGINE OUT AT S1 TO LOF  2,330 FT
                  REFERENCE ZERO (50 ft)         --  not reached, engine out at S1
                  TIRE SPEED                     --  no tire limit given
                ------------------------------------------------------------------------
                LANDING  135,000 lb                                           status: OK
                  APPROACH SPEED              79 KT
                  TOUCHDOWN SPEED             78 KT  no flare
                  AIR DISTANCE               550 FT  from 50 ft
                  GROUND ROLL                750 FT
                  TOTAL DISTANCE           1,300 FT  fits TORA 2,500 ft
                  GO-AROUND, ENGINE OUT  -1,564 FPM  at 50 ft; -1,562 at touchdown
                ------------------------------------------------------------------------
                WARNINGS
                  SCREEN_NOT_REACHED: the climb did not reach 50.0 FT (it sank back to
                  the runway)
                ------------------------------------------------------------------------
                Speeds: knots true airspeed. Limit speeds are rounded to their safe side
                (refusal, S1, VB down; minimum go, approach up), distances up to 10 ft.
                Method: AFFDL-TR-73-21 Vol III Book 2; definitions in docs/method.md.
                Accuracy mode: faithful.
    ToldWeightLimitOk:
      description: The heaviest weight whose card has a decision speed, with the inputs echoed and the card at that weight. A search that ends without a weight (`none_fits`) is still a 200, without `card`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        X-Cache:
          $ref: '#/components/headers/X-Cache'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/ToldWeightLimitResponse'
          examples:
            sample:
              summary: docs/examples/sample-told-weight-limit.json
              value:
                accuracy:
                  mode: faithful
                aircraft_id: milstol-1973-sample
                card:
                  equation_evaluations: 5831
                  runway:
                    braking_friction: 0.3
                    braking_source: rules
                    declared_distances:
                      accelerate_stop_distance_available_ft: 2500.0
                      takeoff_distance_available_ft: 2500.0
                      takeoff_run_available_ft: 2500.0
                    headwind_is_true: false
                    headwind_used_kt: 0.0
                    pressure_altitude_ft: 2500.0
                    slope_percent: 0.0
                    temperature_F: 93.2487961857309
                    wet: false
                    wet_braking_curve: false
                  status: ok
                  takeoff:
                    acceleration_check:
                      distance:
                        card_ft: 1090.0
                        ft: 1086.3609303373592
                      speed_kt: 70.0
                      time_s: 19.181377114188834
                    all_engines_ground_run:
                      card_ft: 2030.0
                      ft: 2026.8434274955193
                    all_engines_to_screen:
                      card_ft: 2790.0
                      ft: 2780.1795806966693
                    brake_energy:
                      speed: null
                      status: not_given
                    climb_out_speed:
                      card_kt: 98.0
                      kt: 98.21808574513362
                    critical_engine_failure_speed:
                      card_kt: 84.0
                      kt: 83.81654483419366
                    critical_field_length:
                      card_ft: 2500.0
                      ft: 2498.593147944188
                    critical_field_length_check:
                      available_ft: 2500.0
                      fits: true
                      required_ft: 2498.593147944188
                    decision:
                      lower:
                        card_kt: 84.0
                        kt: 83.82044512502921
                      lower_set_by: minimum_go_speed
                      s1:
                        card_kt: 83.0
                        kt: 83.8210340569112
                      shortfall_kt: 0.0
                      status: exists
                      upper:
                        card_kt: 83.0
                        kt: 83.8210340569112
                      upper_set_by: refusal_speed
                    engine_out_climb:
                      climb_rate_fpm: -475.57999593682246
                      climbs: false
                      gradient_percent: -5.074730232028806
                      speed_kt: 92.65
                    engine_out_to_liftoff:
                      card_ft: 2500.0
                      ft: 2499.9741106671504
                    liftoff_speed:
                      card_kt: 93.0
                      kt: 92.65
                    minimum_go:
                      available_ft: 2500.0
                      go_distance_ft: 2500.000175546802
                      speed:
                        card_kt: 84.0
                        kt: 83.82044512502921
                      status: found
                      to_screen: false
                    reference_zero: null
                    refusal:
                      accelerate_stop_distance_ft: 2499.9934537482095
                      available_ft: 2500.0
                      speed:
                        card_kt: 83.0
                        kt: 83.8210340569112
                      status: found
                      stop_time_s: 12.730650074084199
                    rotation_speed:
                      card_kt: 91.0
                      kt: 90.71595094488671
                    screen_height_ft: 50.0
                    status: balanced
                    tire_speed: null
                    vmca:
                      card_kt: 85.0
                      kt: 85.0
                    vmcg:
                      card_kt: 65.0
                      kt: 65.0
                  warnings:
                  - code: SCREEN_NOT_REACHED
                    message: the climb did not reach 50.0 FT (it sank back to the runway)
                    severity: warning
                  weight_lb: 136586.6743287776
                conditions:
                  atmosphere:
                    day: hot
                  headwind_kt: 0.0
                  runway:
                    distances:
                      clearway_ft: 0.0
                      stopway_ft: 0.0
                      takeoff_run_available_ft: 2500.0
                    slope_percent: 0.0
                  runway_altitude_ft: 2500.0
                go_to_screen: false
                max_weight_lb: 200000.0
                min_weight_lb: 100000.0
                takeoff_rules:
                  braking_delay_s: 2.0
                  braking_friction: 0.3
                  flap_deg: 25.0
                  liftoff_load_factor_increment: 0.1
                  liftoff_speed_ratio: 1.05
                  reaction_time_s: 1.0
                  rolling_friction: 0.1
                  rotation_rate_dps: 8.0
                  screen_height_ft: 50.0
                  vmca_kt: 85.0
                  vmcg_kt: 65.0
                weight_limit:
                  binding_constraint: decision_speed
                  binding_limits:
                  - decision_speed
                  lower_bound: minimum_go_speed
                  next_critical_field_length_ft: 2498.6074182971674
                  next_weight_lb: 136587.1743287776
                  solver_runs: 25
                  status: found
                  upper_bound: refusal_speed
                  weight_lb: 136586.6743287776
                weight_tolerance_lb: 1.0
    BadRequestTold:
      description: As for the other JSON routes (`malformed-json`, `too-deep`, `incomplete-body`, `http-400`), or `?format` other than `json`/`text` (`invalid-query`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id-Mostly'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                anyOf:
                  - $ref: '#/components/schemas/BodyProblemType'
                  - const: urn:milstol:problem:invalid-query
              status:
                const: 400
          examples:
            invalid-query:
              value:
                detail: '?format=pdf: must be json or text'
                status: 400
                title: A query parameter has a value this route does not take
                type: urn:milstol:problem:invalid-query
    BadRequestCharts:
      description: As for the other JSON routes (`malformed-json`, `too-deep`, `incomplete-body`, `http-400`), or a query parameter with a value the route does not take (`invalid-query`, `?format` other than `json`/`csv`, `?table` other than `points`/`weight-limits`, or `?table=weight-limits` without CSV).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id-Mostly'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                anyOf:
                  - $ref: '#/components/schemas/BodyProblemType'
                  - const: urn:milstol:problem:invalid-query
              status:
                const: 400
          examples:
            invalid-query:
              value:
                detail: '?format=xlsx: must be json or csv'
                status: 400
                title: A query parameter has a value this route does not take
                type: urn:milstol:problem:invalid-query

    BadHttpRequest:
      description: The HTTP layer could not read the request (framing RFC 9112 does not allow, or a header over 8 KiB), or the path, the query or a header is not UTF-8 once decoded (`invalid-utf8`).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                enum:
                  - urn:milstol:problem:http-400
                  - urn:milstol:problem:invalid-utf8
              status:
                const: 400
    BadRequestJson:
      description: |
        The body is not JSON (`malformed-json`, also for an empty body), nests
        deeper than 32 levels (`too-deep`), or ended before its declared length
        (`incomplete-body`; a POST with no body at all is `malformed-json`); or
        the HTTP layer refused the request (`http-400`, without `X-Request-Id`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id-Mostly'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                $ref: '#/components/schemas/BodyProblemType'
              status:
                const: 400
          examples:
            malformed-json:
              value:
                detail: 'byte 55: syntax error while parsing object key - unexpected end of input; expected string literal'
                status: 400
                title: The body is not valid JSON
                type: urn:milstol:problem:malformed-json
            too-deep:
              value:
                detail: arrays and objects nest more than 32 levels deep
                status: 400
                title: The JSON nests too deeply
                type: urn:milstol:problem:too-deep
    BadRequestDeck:
      description: The body ended early (`incomplete-body`), or the HTTP layer refused the request (`http-400`, without `X-Request-Id`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id-Mostly'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                enum:
                  - urn:milstol:problem:incomplete-body
                  - urn:milstol:problem:invalid-utf8
                  - urn:milstol:problem:http-400
              status:
                const: 400
    UnknownAircraft:
      description: |
        The aircraft id is not held by this replica: never sent to it, evicted from
        its cache, or the replica restarted. POST the definition to `/v1/aircraft`
        again (it gets the same id) or send it inline as `aircraft`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:unknown-aircraft
              status:
                const: 404
          examples:
            unknown-aircraft:
              value:
                detail: '/aircraft_id: aircraft 0123456789abcdef0123456789abcdef is not stored here (never sent, or evicted
                  from the cache, or this replica restarted): POST its definition to /v1/aircraft again, or send it inline
                  as "aircraft"'
                pointer: /aircraft_id
                status: 404
                title: Unknown aircraft id
                type: urn:milstol:problem:unknown-aircraft
    NoSuchRoute:
      description: Nothing is served at this path (any path not in this document).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:not-found
              status:
                const: 404
          examples:
            not-found:
              value:
                detail: nothing is served at /v2/takeoff (the API is under /v1; see /openapi.yaml)
                status: 404
                title: No such route
                type: urn:milstol:problem:not-found
    MethodNotAllowed:
      description: The path exists but does not take this method (any method not in this document for the path).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Allow:
          $ref: '#/components/headers/Allow'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:method-not-allowed
              status:
                const: 405
          examples:
            method-not-allowed:
              value:
                detail: 'GET is not allowed on /v1/takeoff; allowed: POST'
                status: 405
                title: Method not allowed
                type: urn:milstol:problem:method-not-allowed
    PayloadTooLarge:
      description: |
        The body is larger than `--max-body-bytes` (`body-too-large`), holds more
        than 262144 JSON values (`too-many-values`), or one of
        its arrays has more values than the service accepts (`too-large`, with the
        `pointer` of the array: 64 breakpoints per aerodynamic axis, 40000
        coefficients, 256 propulsion values, 1000 values per matrix or chart
        axis).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                enum:
                  - urn:milstol:problem:body-too-large
                  - urn:milstol:problem:too-large
                  - urn:milstol:problem:too-many-values
              status:
                const: 413
          examples:
            body-too-large:
              summary: A 200 kB body to a server started with --max-body-bytes 100000
              value:
                detail: the body exceeds 100000 bytes
                status: 413
                title: The request body is larger than this service accepts
                type: urn:milstol:problem:body-too-large
            too-large:
              value:
                detail: '/propulsion/airspeed_kt: at most 256 values'
                pointer: /propulsion/airspeed_kt
                status: 413
                title: A table is larger than this service accepts
                type: urn:milstol:problem:too-large
    BodyTooLarge:
      description: The body is larger than `--max-body-bytes`.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:body-too-large
              status:
                const: 413
    UriTooLong:
      description: The request line is longer than 8 KiB. Sent by the HTTP layer before any route runs.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:http-414
              status:
                const: 414
    UnsupportedMediaType:
      description: The Content-Type is not one the route takes. The JSON routes take `application/json`, `*/*+json`, `application/x-www-form-urlencoded` or none; `/v1/decks` takes `text/plain`, `application/octet-stream`, `application/x-www-form-urlencoded` or none.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:unsupported-media-type
              status:
                const: 415
          examples:
            unsupported-media-type:
              value:
                detail: 'Content-Type text/plain is not accepted here: send application/json'
                status: 415
                title: This route takes JSON
                type: urn:milstol:problem:unsupported-media-type
    UnprocessableJson:
      description: |
        The JSON is well formed but not what the route takes: a field of the wrong
        JSON type (`wrong-type`), a value that breaks a rule, a missing required
        field, an unknown enum value, a table of the wrong size or breakpoints not
        strictly increasing (`invalid-field`), or a field the service does not know
        (`unknown-field`). `pointer` names the field (it is absent when the whole body is not a JSON object).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                $ref: '#/components/schemas/FieldProblemType'
              status:
                const: 422
          examples:
            wrong-type:
              value:
                detail: '/conditions/weight_lb: must be a number'
                pointer: /conditions/weight_lb
                status: 422
                title: A field has the wrong JSON type
                type: urn:milstol:problem:wrong-type
            missing-field:
              value:
                detail: '/conditions/weight_lb: is required'
                pointer: /conditions/weight_lb
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            out-of-range:
              value:
                detail: '/conditions/runway_altitude_ft: must be between -5000 and 40000'
                pointer: /conditions/runway_altitude_ft
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            unknown-enum:
              value:
                detail: '/conditions/atmosphere/day: must be one of standard, tropic, polar, hot, cold, temperature'
                pointer: /conditions/atmosphere/day
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            table-size:
              value:
                detail: '/aero_tables/lift_coefficient: must have 160 values, has 159'
                pointer: /aero_tables/lift_coefficient
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            breakpoints:
              value:
                detail: '/aero_tables/alpha_deg/3: breakpoints must be strictly increasing'
                pointer: /aero_tables/alpha_deg/3
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            weight-is-found:
              summary: A weight given to a weight-limit analysis
              value:
                detail: '/conditions/weight_lb: is what this analysis finds; give min_weight_lb and max_weight_lb'
                pointer: /conditions/weight_lb
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
            unknown-field:
              value:
                detail: '/rules/vmcg: unknown field (check its spelling)'
                pointer: /rules/vmcg
                status: 422
                title: A field this service does not know
                type: urn:milstol:problem:unknown-field
    UnprocessableGrid:
      description: As for a single run (`wrong-type`, `invalid-field`, `unknown-field`, with the `pointer`), or more cases than `--max-grid-cases` (`grid-too-large`, pointer `/weights_lb`; a chart's weight limit counts as 30 cases).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                anyOf:
                  - $ref: '#/components/schemas/FieldProblemType'
                  - const: urn:milstol:problem:grid-too-large
              status:
                const: 422
          examples:
            grid-too-large:
              value:
                detail: '/weights_lb: the grid has 2500 cases; at most 2000 (split it into several requests)'
                pointer: /weights_lb
                status: 422
                title: The grid has more cases than this service solves in one request
                type: urn:milstol:problem:grid-too-large
            chart-too-large:
              value:
                detail: '/weights_lb: the grid has 2480 cases (each weight limit counts as 30); at most 2000 (split it into several requests)'
                pointer: /weights_lb
                status: 422
                title: The grid has more cases than this service solves in one request
                type: urn:milstol:problem:grid-too-large
            needs-rules:
              value:
                detail: '/landing_distance_available_ft: needs "landing_rules"'
                pointer: /landing_distance_available_ft
                status: 422
                title: A field breaks a rule
                type: urn:milstol:problem:invalid-field
    UnprocessableDeck:
      description: |
        The deck cannot be read (`deck-syntax`, with its `line`), a run breaks a
        rule of the physics (`invalid-field`, with the `line` of the run's namelist
        MAIN and a `pointer` under `/runs/<i>`), or the deck asks for more than
        `--max-grid-cases` cases (`grid-too-large`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                enum:
                  - urn:milstol:problem:deck-syntax
                  - urn:milstol:problem:invalid-field
                  - urn:milstol:problem:grid-too-large
              status:
                const: 422
          examples:
            deck-syntax:
              value:
                detail: 'line 1: IATM must be from 0 to 5, found 9 in namelist MAIN'
                line: 1
                status: 422
                title: The input deck could not be read
                type: urn:milstol:problem:deck-syntax
    StoreTooSmall:
      description: The definition is larger than this replica's whole aircraft store (`--aircraft-cache-bytes`), so it could not be kept; send it inline instead, or give the store more room.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:store-too-small
              status:
                const: 507
    InternalError:
      description: The server failed on this request (a bug); it has been logged with the request id.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:internal
              status:
                const: 500
    Refused:
      description: |
        What the HTTP layer refuses before any route runs, and closes the
        connection after: a request line and headers that took longer than 10 s,
        or a body slower than 16 KiB/s after its first 5 s (`request-timeout`,
        408); an `Expect` other than `100-continue` (`http-417`); more than 32 KiB
        or 100 header fields (`http-431`); a method or transfer coding it does not
        implement (`http-501`); an HTTP version other than 1.0 and 1.1
        (`http-505`); more connections, requests or bytes of request bodies at
        once than its limits (`overloaded`, 503, with `Retry-After`).
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Retry-After:
          description: Seconds to wait before retrying; with `overloaded` only.
          required: false
          schema:
            $ref: '#/components/headers/Retry-After/schema'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                enum:
                  - urn:milstol:problem:request-timeout
                  - urn:milstol:problem:http-417
                  - urn:milstol:problem:http-431
                  - urn:milstol:problem:http-501
                  - urn:milstol:problem:http-505
                  - urn:milstol:problem:overloaded
              status:
                enum: [408, 417, 431, 501, 503, 505]
          examples:
            request-timeout:
              value:
                detail: the request line and headers did not arrive within 10000 ms
                status: 408
                title: The request took too long to arrive
                type: urn:milstol:problem:request-timeout
    Overloaded:
      description: More than `--max-in-flight` requests are queued or in progress, more than `--max-connections` connections are open, or more than `--max-body-bytes-in-flight` bytes of request bodies are held; retry after `Retry-After` seconds. `/healthz`, `/readyz` and `/metrics` are answered on the connection front's own thread and never wait behind other requests.
      headers:
        X-Request-Id:
          $ref: '#/components/headers/X-Request-Id'
        Retry-After:
          $ref: '#/components/headers/Retry-After'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
            properties:
              type:
                const: urn:milstol:problem:overloaded
              status:
                const: 503
          examples:
            overloaded:
              summary: A server started with --max-in-flight 1, while a matrix was running
              value:
                detail: the server is at its limit of 1 requests in flight; retry shortly
                status: 503
                title: Too many requests in flight
                type: urn:milstol:problem:overloaded

  schemas:
    FieldSchema:
      type: object
      description: The server's field lists, one array per input object.
      additionalProperties: false
      required: [conditions, atmosphere, takeoff_rules, landing_rules, accuracy, aircraft, alpha_limits, coefficient_increment, propulsion, surface_friction, brakes_and_tires, wind_factors, v1, rotation_speed, flare, runway, declared_distances, surface, wind, field, temperature]
      properties:
        conditions: {$ref: '#/components/schemas/FieldList'}
        atmosphere: {$ref: '#/components/schemas/FieldList'}
        takeoff_rules: {$ref: '#/components/schemas/FieldList'}
        landing_rules: {$ref: '#/components/schemas/FieldList'}
        accuracy: {$ref: '#/components/schemas/FieldList'}
        aircraft: {$ref: '#/components/schemas/FieldList'}
        alpha_limits: {$ref: '#/components/schemas/FieldList'}
        coefficient_increment: {$ref: '#/components/schemas/FieldList'}
        propulsion: {$ref: '#/components/schemas/FieldList'}
        surface_friction: {$ref: '#/components/schemas/FieldList'}
        brakes_and_tires: {$ref: '#/components/schemas/FieldList'}
        wind_factors: {$ref: '#/components/schemas/FieldList'}
        v1: {$ref: '#/components/schemas/FieldList'}
        rotation_speed: {$ref: '#/components/schemas/FieldList'}
        flare: {$ref: '#/components/schemas/FieldList'}
        runway: {$ref: '#/components/schemas/FieldList'}
        declared_distances: {$ref: '#/components/schemas/FieldList'}
        surface: {$ref: '#/components/schemas/FieldList'}
        wind: {$ref: '#/components/schemas/FieldList'}
        field: {$ref: '#/components/schemas/FieldList'}
        temperature: {$ref: '#/components/schemas/FieldList'}
    FieldList:
      type: array
      items:
        $ref: '#/components/schemas/FieldDescriptor'
    FieldDescriptor:
      type: object
      additionalProperties: false
      required: [name, label, unit, listing, type, required]
      properties:
        name:
          type: string
          description: 'The field''s name on the wire.'
        label:
          type: string
          description: 'A short label for a form.'
        unit:
          type: string
          description: 'Its unit (`lb`, `ft`, `kt`, `deg`, `s`, `deg/s`, `ft/s`, `g`, `ft2`, `°F`, `%`, `psi`); empty for a ratio, a count or a choice.'
        listing:
          type: string
          description: 'The 1973 listing''s name of the variable (`DFLP`, `VMCGK`); empty where it has none.'
        type: {type: string, enum: [number, string]}
        required:
          type: boolean
          description: 'Whether it must be given (then it has no default).'
        default:
          type: [number, string]
          description: 'The value taken when it is absent.'
        minimum: {type: number}
        exclusiveMinimum: {type: number}
        maximum: {type: number}
        exclusiveMaximum: {type: number}
        multipleOf: {type: number}
        enum: {type: array, items: {type: string}}
        only_with:
          type: object
          description: 'Taken only with this choice of another field of the object (`{"day": "temperature"}`).'
          additionalProperties: {type: string}
        range_by_unit:
          type: object
          description: 'The range by the unit given beside the value (the object''s `unit` choice), for a value whose range depends on it: `{"inHg": {"minimum": 25, "maximum": 32.5}, "hPa": {"minimum": 846, "maximum": 1100}}` for an altimeter setting.'
          additionalProperties:
            type: object
            additionalProperties: false
            properties:
              minimum: {type: number}
              exclusiveMinimum: {type: number}
              maximum: {type: number}
              exclusiveMaximum: {type: number}
              multipleOf: {type: number}
    Problem:
      type: object
      description: An RFC 9457 problem.
      additionalProperties: false
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          description: '`urn:milstol:problem:<slug>`; the slugs are listed in the introduction.'
          pattern: '^urn:milstol:problem:[a-z0-9-]+$'
        title:
          type: string
          description: A short summary of the problem type.
        status:
          type: integer
          description: The HTTP status code.
          minimum: 400
          maximum: 599
        detail:
          type: string
          description: 'What was wrong with this request, starting with the field''s pointer when there is one (`/conditions/weight_lb: must be > 0`).'
        pointer:
          type: string
          description: The JSON pointer (RFC 6901) of the offending field in the request body; absent when the problem is not about one field.
          format: json-pointer
        line:
          type: integer
          description: The input deck's line (1-based), for deck errors.
          minimum: 1

    BodyProblemType:
      description: Why a JSON body could not be read.
      enum:
        - urn:milstol:problem:malformed-json
        - urn:milstol:problem:too-deep
        - urn:milstol:problem:incomplete-body
        - urn:milstol:problem:invalid-utf8
        - urn:milstol:problem:http-400
    FieldProblemType:
      description: Why a JSON body's fields were refused.
      enum:
        - urn:milstol:problem:wrong-type
        - urn:milstol:problem:invalid-field
        - urn:milstol:problem:unknown-field

    AircraftIdEcho:
      type: string
      description: The aircraft solved (the content hash of an inline one).
    AircraftIdString:
      type: string
      description: An aircraft id (see the introduction).
      minLength: 1
      maxLength: 100
      examples: [milstol-1973-sample]

    Health:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          type: string
          const: ok
    Readiness:
      type: object
      additionalProperties: false
      required: [status]
      properties:
        status:
          type: string
          enum: [ready, draining]

    # ------------------------------------------------------------- aircraft
    AircraftDefinition:
      type: object
      description: |
        An aircraft as the report's namelists AERT1 (aerodynamics) and THT1
        (propulsion) describe it. Only `configuration`, `wing_area_ft2`, the two
        alpha limit sets, `aero_tables` and the required propulsion tables must be
        given.
      additionalProperties: false
      required: [configuration, wing_area_ft2, takeoff_limits, landing_limits, aero_tables, propulsion]
      properties:
        name:
          type: [string, 'null']
          description: A label, part of the content hash. Default `""`.
          maxLength: 200
          default: ''
        configuration:
          type: string
          description: 'JFIG: the powered-lift concept (1 mechanical flap / vectored thrust, 2 externally blown flap, 3 internally blown flap).'
          enum: [mechanical_flap_vectored_thrust, externally_blown_flap, internally_blown_flap]
        wing_area_ft2:
          type: number
          description: S, wing reference area (ft²). Must be > 0.
          exclusiveMinimum: 0
        wing_span_ft:
          type: [number, 'null']
          description: BW, wing span (ft); not used by the equations. Default 0.
          minimum: 0
          default: 0
        quarter_chord_height_ft:
          type: [number, 'null']
          description: C4HT, height of the wing quarter chord above the ground (ft). Default 0.
          minimum: 0
          default: 0
        wing_incidence_deg:
          type: [number, 'null']
          description: WINCD, wing incidence to the fuselage reference line (deg), -30 to 30. Default 0.
          minimum: -30
          maximum: 30
          default: 0
        flat_plate_drag_area_ft2:
          type: [number, 'null']
          description: FBP, equivalent flat-plate drag area added to the table drag (ft²). Default 0.
          minimum: 0
          default: 0
        lift_dumpers:
          oneOf:
            - $ref: '#/components/schemas/CoefficientIncrement'
            - type: 'null'
          description: DCLSP, DCDSP, the lift and drag coefficient increments of the lift dumpers (spoilers) deployed on the landing roll. Default 0, 0.
        engine_out_controls:
          oneOf:
            - $ref: '#/components/schemas/CoefficientIncrement'
            - type: 'null'
          description: EODCL, EODCD, the lift and drag coefficient increments of the controls trimming an engine failure. Default 0, 0.
        takeoff_limits:
          $ref: '#/components/schemas/AlphaLimits'
          description: The angle-of-attack limits at the takeoff flap (first AERT1).
        landing_limits:
          $ref: '#/components/schemas/AlphaLimits'
          description: The angle-of-attack limits at the landing flap (the AERT1 read for the landing).
        aero_tables:
          $ref: '#/components/schemas/AeroTables'
        propulsion:
          $ref: '#/components/schemas/Propulsion'
        max_crosswind_kt:
          type: [number, 'null']
          description: The demonstrated crosswind (14 CFR 25.237), 1 to 100 kt. With a wind, the runs say whether its crosswind component (the gust's when larger) is within it. Absent, no crosswind status.
          minimum: 1
          maximum: 100
        surface_friction:
          oneOf:
            - $ref: '#/components/schemas/SurfaceFriction'
            - type: 'null'
          description: This aircraft's braking on reported surfaces (RCR, RCAM, the FAR 25.109(c) wet curve's tire pressure and anti-skid). Absent, the defaults of docs/method.md, "Surface".
        brakes_and_tires:
          oneOf:
            - $ref: '#/components/schemas/BrakesAndTires'
            - type: 'null'
          description: The brake energy and tire speed limits the TOLD card checks. Absent, the card has no brake-energy speed and no tire check.
    CanonicalAircraftDefinition:
      description: 'The canonical definition, as stored and hashed: every field present, defaults filled in, empty optional tables as `[]`.'
      allOf:
        - $ref: '#/components/schemas/AircraftDefinition'
        - required:
            - name
            - configuration
            - wing_area_ft2
            - wing_span_ft
            - quarter_chord_height_ft
            - wing_incidence_deg
            - flat_plate_drag_area_ft2
            - lift_dumpers
            - engine_out_controls
            - takeoff_limits
            - landing_limits
            - aero_tables
            - propulsion
          properties:
            lift_dumpers:
              allOf:
                - $ref: '#/components/schemas/CoefficientIncrement'
              required: [delta_cl, delta_cd]
            engine_out_controls:
              allOf:
                - $ref: '#/components/schemas/CoefficientIncrement'
              required: [delta_cl, delta_cd]
            propulsion:
              allOf:
                - $ref: '#/components/schemas/Propulsion'
              required:
                - engine_count
                - scale
                - thrust_incidence_deg
                - reverse_mode
                - airspeed_kt
                - max_gross_thrust_lb
                - ram_drag_lb
                - idle_gross_thrust_lb
                - slot_thrust_lb
                - reverse_thrust_lb
                - windmill_drag_lb
    CoefficientIncrement:
      type: object
      additionalProperties: false
      properties:
        delta_cl:
          type: [number, 'null']
          description: Lift coefficient increment. Default 0.
          default: 0
        delta_cd:
          type: [number, 'null']
          description: Drag coefficient increment. Default 0.
          default: 0
    AlphaLimits:
      type: object
      additionalProperties: false
      required: [stall_alpha_deg, max_alpha_deg, ground_contact_alpha_deg]
      properties:
        stall_alpha_deg:
          type: number
          description: ACLMD, the angle of attack of maximum lift (deg), -90 to 90.
          minimum: -90
          maximum: 90
        max_alpha_deg:
          type: number
          description: ALPMX, the largest angle of attack allowed in flight (deg), -90 to 90.
          minimum: -90
          maximum: 90
        ground_contact_alpha_deg:
          type: number
          description: GALMX, the angle of attack at which the tail touches the ground (deg), 0 to 90.
          minimum: 0
          maximum: 90
    AeroTables:
      type: object
      description: |
        Lift and drag coefficients tabulated over angle of attack (XC), thrust
        coefficient (YC) and flap deflection (ZC), interpolated as the listing's
        LOOK (four-point Lagrange on each axis, linear beyond the ends). Each axis
        has 4 to 64 strictly increasing breakpoints; each coefficient table has
        exactly len(alpha) x len(thrust_coefficient) x len(flap) values, alpha
        varying fastest, then thrust coefficient, then flap
        (index = i + nx*(j + ny*k)).
      additionalProperties: false
      required: [alpha_deg, thrust_coefficient, flap_deg, lift_coefficient, drag_coefficient]
      properties:
        alpha_deg:
          type: array
          description: XC, angle-of-attack breakpoints (deg), strictly increasing.
          items:
            type: number
          minItems: 4
          maxItems: 64
        thrust_coefficient:
          type: array
          description: YC, thrust-coefficient breakpoints, strictly increasing.
          items:
            type: number
          minItems: 4
          maxItems: 64
        flap_deg:
          type: array
          description: ZC, flap-deflection breakpoints (deg), strictly increasing.
          items:
            type: number
          minItems: 4
          maxItems: 64
        lift_coefficient:
          type: array
          description: CLA, lift coefficients, alpha fastest.
          items:
            type: number
          minItems: 64
          maxItems: 40000
        drag_coefficient:
          type: array
          description: CDA, drag coefficients (including thrust recovery, so they may be negative), alpha fastest.
          items:
            type: number
          minItems: 64
          maxItems: 40000
    Propulsion:
      type: object
      description: |
        Per-engine thrust tables against true airspeed (THT1), interpolated as the
        listing's FIND (cubic through four points, linear beyond the ends). Every
        table has one value per `airspeed_kt` breakpoint; an optional table that
        is absent or `[]` is zero.
      additionalProperties: false
      required: [airspeed_kt, max_gross_thrust_lb, ram_drag_lb, idle_gross_thrust_lb]
      properties:
        engine_count:
          type: [number, 'null']
          description: ENGNO, the number of engines, a whole number from 2 to 16. Default 4.
          minimum: 2
          maximum: 16
          multipleOf: 1
          default: 4
        scale:
          type: [number, 'null']
          description: SCALE, the factor applied to every thrust table. Must be > 0. Default 1.
          exclusiveMinimum: 0
          default: 1
        thrust_incidence_deg:
          type: [number, 'null']
          description: THID, thrust line incidence to the wing chord (deg), -90 to 90. Default 0.
          minimum: -90
          maximum: 90
          default: 0
        reverse_mode:
          type: [string, 'null']
          description: 'NENG: which engines give reverse thrust on the landing roll: `none`, `all_engines`, or `engine_out_symmetric` (the failed engine and its opposite idle). Default `all_engines`.'
          enum: [none, all_engines, engine_out_symmetric, null]
          default: all_engines
        airspeed_kt:
          type: array
          description: VKS, true airspeed breakpoints (kt), 2 to 256, strictly increasing.
          items:
            type: number
          minItems: 2
          maxItems: 256
        max_gross_thrust_lb:
          type: array
          description: THST, maximum gross thrust per engine (lb), every value > 0.
          items:
            type: number
            exclusiveMinimum: 0
          minItems: 2
          maxItems: 256
        ram_drag_lb:
          type: array
          description: RDRG, ram drag per engine (lb).
          items:
            type: number
          minItems: 2
          maxItems: 256
        idle_gross_thrust_lb:
          type: array
          description: TIDL, idle gross thrust per engine (lb).
          items:
            type: number
          minItems: 2
          maxItems: 256
        slot_thrust_lb:
          type: [array, 'null']
          description: TSLT, slot (internally blown flap) thrust per engine (lb). Optional.
          items:
            type: number
          maxItems: 256
          default: []
        reverse_thrust_lb:
          type: [array, 'null']
          description: TREV, reverse thrust per engine (lb, negative). Optional.
          items:
            type: number
          maxItems: 256
          default: []
        windmill_drag_lb:
          type: [array, 'null']
          description: DWME, windmilling drag of a failed engine (lb). Optional.
          items:
            type: number
          maxItems: 256
          default: []
    AircraftCreated:
      type: object
      additionalProperties: false
      required: [id, created, href]
      properties:
        id:
          type: string
          description: The content hash (32 lowercase hex digits).
          pattern: '^[0-9a-f]{32}$'
        created:
          type: boolean
          description: True when this request stored it (201), false when the replica already held it (200).
        href:
          type: string
          description: '`/v1/aircraft/<id>`'
          pattern: '^/v1/aircraft/[0-9a-f]{32}$'
    AircraftList:
      type: object
      additionalProperties: false
      required: [builtin, stored]
      properties:
        builtin:
          type: array
          description: The aircraft compiled into the server; never evicted.
          items:
            type: object
            additionalProperties: false
            required: [id, content_id, name, href]
            properties:
              id:
                type: string
                description: The readable id it is built in under.
              content_id:
                type: string
                pattern: '^[0-9a-f]{32}$'
                description: Its content hash, under which it is found too (posting the same definition finds it).
              name:
                type: string
              href:
                type: string
                pattern: '^/v1/aircraft/[^/]+$'
        stored:
          type: array
          description: The ids this replica holds now, most recently used first. The cache may evict any of them.
          items:
            type: string
            pattern: '^[0-9a-f]{32}$'

    # ------------------------------------------------------------- inputs
    Atmosphere:
      type: object
      description: |
        IATM: the 1962 US Standard Atmosphere (pressure altitude) with the
        standard day's temperature, a MIL-STD-210A day (tropic, polar, hot, cold),
        or a temperature of the caller's (`temperature`, with TEMF).
      additionalProperties: false
      properties:
        day:
          type: [string, 'null']
          description: 'IATM 0 `standard`, 1 `tropic`, 2 `polar`, 3 `hot`, 4 `cold`, 5 `temperature`. Default `standard`.'
          enum: [standard, tropic, polar, hot, cold, temperature, null]
          default: standard
        temperature_F:
          type: [number, 'null']
          description: TEMF, the ambient temperature (°F), -100 to 160; required with, and only allowed with, `"day":"temperature"`.
          minimum: -100
          maximum: 160
      anyOf:
        - description: A temperature of the caller's.
          required: [day, temperature_F]
          properties:
            day:
              const: temperature
            temperature_F:
              type: number
        - description: A standard or MIL-STD-210A day, without temperature_F (null is absent).
          properties:
            day:
              enum: [standard, tropic, polar, hot, cold, null]
            temperature_F:
              type: 'null'
    Runway:
      type: object
      description: The runway in the direction of the takeoff or landing (docs/method.md, "Runway and environment").
      additionalProperties: false
      properties:
        heading_deg:
          type: [number, 'null']
          description: The runway's heading, 0 to 360 deg, in the wind's reference (true or magnetic alike). Needed with a wind.
          minimum: 0
          maximum: 360
        slope_percent:
          type: [number, 'null']
          description: The slope along the direction of motion, uphill positive, -5 to 5 %. Default 0.
          minimum: -5
          maximum: 5
          default: 0
        distances:
          oneOf:
            - $ref: '#/components/schemas/DeclaredDistances'
            - type: 'null'
        surface:
          oneOf:
            - $ref: '#/components/schemas/Surface'
            - type: 'null'
    DeclaredDistances:
      type: object
      description: |
        Declared distances (14 CFR 1.1, ICAO Annex 14): TODA = TORA + clearway,
        ASDA = TORA + stopway. A clearway or stopway needs a TORA; a clearway is
        at most half the TORA (ICAO Annex 14 3.5.1: a longer one is refused).
      additionalProperties: false
      properties:
        takeoff_run_available_ft:
          type: [number, 'null']
          description: TORA (ft), > 0 and at most 50000.
          exclusiveMinimum: 0
          maximum: 50000
        clearway_ft:
          type: [number, 'null']
          description: Clearway beyond the TORA (ft), 0 to 50000. Default 0.
          minimum: 0
          maximum: 50000
          default: 0
        stopway_ft:
          type: [number, 'null']
          description: Stopway beyond the TORA (ft), 0 to 50000. Default 0.
          minimum: 0
          maximum: 50000
          default: 0
        landing_distance_available_ft:
          type: [number, 'null']
          description: LDA (ft), > 0 and at most 50000.
          exclusiveMinimum: 0
          maximum: 50000
    Surface:
      type: object
      description: |
        What sets the braking coefficient, highest precedence first:
        `braking_friction` > `rcam` > `rcr` > `condition`; with none, the
        rules' `braking_friction`. `condition` wet takes the FAR 25.109(c) wet
        curve (falls with ground speed). Whether the runway counts as wet for
        the rules comes from `condition`, else the code or reading (RCAM below 6,
        RCR below 23), else dry.
      additionalProperties: false
      properties:
        condition:
          type: [string, 'null']
          enum: [dry, wet, null]
        rcr:
          type: [number, 'null']
          description: USAF runway condition reading, a whole number 1 to 26 (23 is dry).
          minimum: 1
          maximum: 26
          multipleOf: 1
        rcam:
          type: [number, 'null']
          description: FAA runway condition code (AC 150/5200-30D), a whole number 1 to 6 (6 is dry; 0, nil braking, is refused).
          minimum: 1
          maximum: 6
          multipleOf: 1
        braking_friction:
          type: [number, 'null']
          description: An explicit airplane braking coefficient, 0 to 1.
          minimum: 0
          maximum: 1
    Wind:
      type: object
      description: A reported wind in true knots (not the 1973 headwind's equivalent knots).
      additionalProperties: false
      required: [from_deg, speed_kt]
      properties:
        from_deg:
          type: number
          description: Where it blows from, 0 to 360 deg.
          minimum: 0
          maximum: 360
        speed_kt:
          type: number
          description: The steady speed, 0 to 100 kt.
          minimum: 0
          maximum: 100
        gust_kt:
          type: [number, 'null']
          description: The peak gust, 0 to 150 kt and at least `speed_kt`.
          minimum: 0
          maximum: 150
    FieldPressure:
      type: object
      description: The field elevation and its altimeter setting (QNH); the runway's pressure altitude is computed from them.
      additionalProperties: false
      required: [elevation_ft, altimeter_setting]
      properties:
        elevation_ft:
          type: number
          description: Field elevation (ft), -1500 to 40000.
          minimum: -1500
          maximum: 40000
        altimeter_setting:
          type: number
          description: QNH, 25 to 32.5 inHg or 846 to 1100 hPa by `unit`.
        unit:
          type: [string, 'null']
          enum: [inHg, hPa, null]
          default: inHg
    Temperature:
      type: object
      description: The outside air temperature.
      additionalProperties: false
      required: [value]
      properties:
        value:
          type: number
          description: -100 to 160 deg F, or -73 to 71 deg C, by `unit`.
        unit:
          type: [string, 'null']
          enum: [F, C, null]
          default: F
    WindFactors:
      type: object
      description: Factors on the wind component along the runway. Under far-25 at most 0.5 of a headwind and at least 1.5 of a tailwind (FAR 25.105(d)(1), 25.125(f)).
      additionalProperties: false
      properties:
        headwind:
          type: [number, 'null']
          minimum: 0
          maximum: 1
          default: 1
        tailwind:
          type: [number, 'null']
          minimum: 1
          maximum: 3
          default: 1
    V1Selection:
      type: object
      description: The far-25 V1.
      additionalProperties: false
      properties:
        choice:
          type: [string, 'null']
          description: '`balanced` (ASD = TOD), `lowest` or `highest` of the V1 range of the declared distances, or `given`.'
          enum: [balanced, lowest, highest, given, null]
          default: balanced
        speed_kt:
          type: [number, 'null']
          description: With `choice` given (and only then), 1 to 400 kt.
          minimum: 1
          maximum: 400
    RotationSpeed:
      type: object
      description: The far-25 VR, raised to V1 and to 1.05 VMCA when below them (FAR 25.107(e)).
      additionalProperties: false
      required: [value]
      properties:
        reference:
          type: [string, 'null']
          enum: [speed, stall_speed, vmca, null]
          default: speed
        value:
          type: number
          description: kt (1 to 400) with `speed`; a ratio (0.5 to 3) to the engine-out power-on stall speed or to VMCA.
    Flare:
      type: object
      description: The far-25 flare from the steady approach; give one of `pitch_rate_dps` and `load_factor_increment`.
      additionalProperties: false
      properties:
        initiation_height_ft:
          type: [number, 'null']
          description: The height the flare begins at, > 0 and at most the obstacle height. Default 20.
          exclusiveMinimum: 0
          maximum: 2000
          default: 20
        pitch_rate_dps:
          type: [number, 'null']
          minimum: 0.1
          maximum: 20
        load_factor_increment:
          type: [number, 'null']
          minimum: 0.01
          maximum: 1
        touchdown_sink_rate_fps:
          type: [number, 'null']
          description: The sink rate the flare ends at, 0 to 20 ft/s. Default 3.
          minimum: 0
          maximum: 20
          default: 3
    SurfaceFriction:
      type: object
      description: An aircraft's braking on reported surfaces; every coefficient is capped at the dry one.
      additionalProperties: false
      properties:
        dry_braking_friction:
          type: [number, 'null']
          description: Default the rules' braking_friction.
          minimum: 0.01
          maximum: 1
        rcr:
          type: [array, 'null']
          description: Runway condition readings, increasing, 1 to 26.
          items: {type: number, minimum: 1, maximum: 26}
          maxItems: 64
        rcr_braking_friction:
          type: [array, 'null']
          description: The coefficient at each reading (linear between, held beyond).
          items: {type: number, minimum: 0, maximum: 1}
          maxItems: 64
        rcam_braking_friction:
          type: [array, 'null']
          description: Five coefficients, runway condition codes 1 to 5.
          items: {type: number, minimum: 0, maximum: 1}
          maxItems: 64
        max_tire_pressure_psi:
          type: [number, 'null']
          description: FAR 25.109(c)(1)'s tire pressure, 10 to 300 psi. Default 200.
          minimum: 10
          maximum: 300
          default: 200
        antiskid:
          type: [string, 'null']
          description: FAR 25.109(c)(2)'s anti-skid system.
          enum: [on_off, quasi_modulating, fully_modulating, null]
          default: fully_modulating
        antiskid_efficiency:
          type: [number, 'null']
          description: A demonstrated anti-skid efficiency instead, 0.05 to 1.
          minimum: 0.05
          maximum: 1

    Conditions:
      type: object
      description: Namelist MAIN, one case.
      additionalProperties: false
      required: [weight_lb]
      properties:
        weight_lb:
          type: number
          description: WT, gross weight (lb), > 0 and at most 5,000,000.
          exclusiveMinimum: 0
          maximum: 5000000
        runway_altitude_ft:
          type: [number, 'null']
          description: HF, runway pressure altitude (ft), -5000 to 40000. Default 0.
          minimum: -5000
          maximum: 40000
          default: 0
        headwind_kt:
          type: [number, 'null']
          description: VWK, headwind (knots equivalent airspeed; negative is a tailwind), -50 to 100. Default 0.
          minimum: -50
          maximum: 100
          default: 0
        atmosphere:
          oneOf:
            - $ref: '#/components/schemas/Atmosphere'
            - type: 'null'
          description: 'IATM, TEMF. Default `{"day":"standard"}`.'
        runway:
          oneOf:
            - $ref: '#/components/schemas/Runway'
            - type: 'null'
          description: The runway (heading, slope, declared distances, surface). Absent, the 1973 runway (level, unlimited, the rules' friction pair).
        wind:
          oneOf:
            - $ref: '#/components/schemas/Wind'
            - type: 'null'
          description: A reported wind, resolved on the runway's heading (needs `runway.heading_deg`, and `headwind_kt` left 0).
        field:
          oneOf:
            - $ref: '#/components/schemas/FieldPressure'
            - type: 'null'
          description: Field elevation and altimeter setting (QNH), giving the runway's pressure altitude instead of `runway_altitude_ft` (left 0).
        temperature:
          oneOf:
            - $ref: '#/components/schemas/Temperature'
            - type: 'null'
          description: The outside air temperature in deg F or deg C, instead of an `atmosphere` day (left standard).
    TakeoffRules:
      type: object
      description: Namelist TAKEOF1, the takeoff ground rules (report figure 1-1). Only `vmcg_kt` must be given.
      additionalProperties: false
      required: [vmcg_kt]
      properties:
        flap_deg:
          type: [number, 'null']
          description: DFLP, takeoff flap deflection (deg), -90 to 90. Default 25.
          minimum: -90
          maximum: 90
          default: 25
        liftoff_speed_ratio:
          type: [number, 'null']
          description: VSC, the liftoff speed as a ratio of VMCA (or of the stall speed when that is higher), > 0. Default 1.05.
          exclusiveMinimum: 0
          default: 1.05
        liftoff_load_factor_increment:
          type: [number, 'null']
          description: DGLO, the normal load factor increment (g) available at liftoff, 0 to 5. Default 0.10.
          minimum: 0
          maximum: 5
          default: 0.1
        rolling_friction:
          type: [number, 'null']
          description: RCOEF, the rolling friction coefficient, 0 to 1. Default 0.10.
          minimum: 0
          maximum: 1
          default: 0.1
        braking_friction:
          type: [number, 'null']
          description: BCOEF, the braking friction coefficient, 0 to 1. Default 0.30.
          minimum: 0
          maximum: 1
          default: 0.3
        vmcg_kt:
          type: number
          description: VMCGK, the minimum control speed on the ground (kt), > 0 and at most 400. Required. V1 is never below it.
          exclusiveMinimum: 0
          maximum: 400
        vmca_kt:
          type: [number, 'null']
          description: VMCAK, the minimum control speed in the air (kt), 0 to 400; 0 lets the stall speed govern the liftoff speed. Default 0.
          minimum: 0
          maximum: 400
          default: 0
        rotation_rate_dps:
          type: [number, 'null']
          description: ROTATN, the pitch rate of the rotation (deg/s), > 0 and at most 60. Default 8.
          exclusiveMinimum: 0
          maximum: 60
          default: 8
        reaction_time_s:
          type: [number, 'null']
          description: TIMR, the pilot's reaction time after the engine failure before the abort begins (s), 0 to 60. Default 1.
          minimum: 0
          maximum: 60
          default: 1
        braking_delay_s:
          type: [number, 'null']
          description: TIMB, the time from the end of the reaction time to full braking (s), 0 to 60. Default 2.
          minimum: 0
          maximum: 60
          default: 2
        standard:
          type: [string, 'null']
          description: |
            The rule set (docs/method.md, "Rule sets"): `milstol-1973` (the
            default) is the 1973 program's balanced field to liftoff; `far-25` is
            14 CFR 25.105-25.121: accelerate-stop both ways with 2 s at V1, the
            takeoff distance and run to the screen with the 1.15 all-engines
            factor, the V1 range of the declared distances, the second segment.
          enum: [milstol-1973, far-25, null]
          default: milstol-1973
        screen_height_ft:
          type: [number, 'null']
          description: The height the continued takeoff is carried to past liftoff, 1 to 1000 ft. Absent, milstol-1973 ends at liftoff; far-25 takes 35 ft, 15 ft on a wet runway (FAR 25.113).
          minimum: 1
          maximum: 1000
        climb_attitude_deg:
          type: [number, 'null']
          description: The attitude the pitch law holds after liftoff, 0.5 to 45 deg. Absent, the steady climb attitude at the liftoff speed (docs/method.md, "Past liftoff").
          minimum: 0.5
          maximum: 45
        v2_stall_margin:
          type: [number, 'null']
          description: V2 against the reference stall speed VSR, 1 to 2 (FAR 25.107(b)(1) 1.13; 1.08 for powered lift). Default 1.13.
          minimum: 1
          maximum: 2
          default: 1.13
        wind_factors:
          oneOf:
            - $ref: '#/components/schemas/WindFactors'
            - type: 'null'
          description: Factors on the wind along the runway. Absent, 1 and 1 under milstol-1973, 0.5 and 1.5 under far-25 (FAR 25.105(d)(1)).
        v1:
          oneOf:
            - $ref: '#/components/schemas/V1Selection'
            - type: 'null'
          description: far-25 only. Which V1 the takeoff is computed at. Absent, the balanced one.
        rotation_speed:
          oneOf:
            - $ref: '#/components/schemas/RotationSpeed'
            - type: 'null'
          description: far-25 only. VR as a speed or a ratio to the stall speed or VMCA (FAR 25.107(e)). Absent, the 1973 method's VR for the same case.
    LandingRules:
      type: object
      description: Namelist LAND1, the landing ground rules (report figure 1-2). Every field has a default.
      additionalProperties: false
      properties:
        flap_deg:
          type: [number, 'null']
          description: DFLP, landing flap deflection (deg), -90 to 90. Default 60.
          minimum: -90
          maximum: 90
          default: 60
        obstacle_height_ft:
          type: [number, 'null']
          description: HFOB, the obstacle height (ft), > 0 and at most 2000. Default 50.
          exclusiveMinimum: 0
          maximum: 2000
          default: 50
        rotation_rate_dps:
          type: [number, 'null']
          description: ROTATN, the nose-down pitch rate after touchdown (deg/s), > 0 and at most 60. Default 8.
          exclusiveMinimum: 0
          maximum: 60
          default: 8
        brake_delay_s:
          type: [number, 'null']
          description: TBRK, the time from nosewheel contact to braking (s), 0 to 60. Default 2.
          minimum: 0
          maximum: 60
          default: 2
        dumper_delay_s:
          type: [number, 'null']
          description: TSP, the time from nosewheel contact to lift dumper deployment (s), 0 to 60. Default 2.
          minimum: 0
          maximum: 60
          default: 2
        reverse_delay_s:
          type: [number, 'null']
          description: TREV, the time from nosewheel contact to reverse thrust (s), 0 to 60. Default 2.
          minimum: 0
          maximum: 60
          default: 2
        approach_speed_ratio:
          type: [number, 'null']
          description: APR, the approach speed as a ratio of the stall speed, > 0 and at most 5 (raised when the limits require it). Default 1.10.
          exclusiveMinimum: 0
          maximum: 5
          default: 1.1
        obstacle_load_factor_increment:
          type: [number, 'null']
          description: DGTH, the normal load factor increment (g) available at the obstacle, 0 to 5. Default 0.30.
          minimum: 0
          maximum: 5
          default: 0.3
        touchdown_load_factor_increment:
          type: [number, 'null']
          description: DGTD, the normal load factor increment (g) available at touchdown, 0 to 5. Default 0.15.
          minimum: 0
          maximum: 5
          default: 0.15
        rolling_friction:
          type: [number, 'null']
          description: RCOEF, the rolling friction coefficient, 0 to 1. Default 0.10.
          minimum: 0
          maximum: 1
          default: 0.1
        braking_friction:
          type: [number, 'null']
          description: BCOEF, the braking friction coefficient, 0 to 1. Default 0.30.
          minimum: 0
          maximum: 1
          default: 0.3
        glide_slope_deg:
          type: [number, 'null']
          description: GAMMA, the approach flight path angle (deg), < 0 and at least -45. Default -7.5. Made shallower when it would exceed the sink rate limit.
          minimum: -45
          exclusiveMaximum: 0
          default: -7.5
        max_sink_rate_fps:
          type: [number, 'null']
          description: RS, the largest rate of sink at touchdown (ft/s), > 0 and at most 100. Default 10.
          exclusiveMinimum: 0
          maximum: 100
          default: 10
        vmcg_kt:
          type: [number, 'null']
          description: VMCGK, the minimum control speed on the ground (kt), 0 to 400. Default 0.
          minimum: 0
          maximum: 400
          default: 0
        vmca_kt:
          type: [number, 'null']
          description: VMCAK, the minimum control speed in the air (kt), 0 to 400; the approach speed is not below it. Default 0.
          minimum: 0
          maximum: 400
          default: 0
        standard:
          type: [string, 'null']
          description: |
            The rule set: `milstol-1973` (the default) is the 1973 no-flare
            landing with the devices after nosedown; `far-25` is 14 CFR 25.125
            from the screen height with an optional flare, the devices armed from
            touchdown, and the operating factors of 14 CFR 121.195 against LDA.
          enum: [milstol-1973, far-25, null]
          default: milstol-1973
        vref_stall_margin:
          type: [number, 'null']
          description: VREF against the landing reference stall speed, 1 to 2 (FAR 25.125(b)(2)(i) 1.23). Default 1.23.
          minimum: 1
          maximum: 2
          default: 1.23
        wind_factors:
          oneOf:
            - $ref: '#/components/schemas/WindFactors'
            - type: 'null'
          description: As the takeoff's (FAR 25.125(f)).
        flare:
          oneOf:
            - $ref: '#/components/schemas/Flare'
            - type: 'null'
          description: far-25 only. The flare from the steady approach. Absent, the glide is held to touchdown.
    HistoryOptions:
      type: object
      description: What the response carries besides the summary. The options are part of the result cache key.
      additionalProperties: false
      properties:
        history:
          type: [string, 'null']
          description: |
            `none`: no history. `conditions`: every condition the 1973 program
            printed (report Tables 4-8, 4-9). `all`: those and every integration
            step. Default `none`.
          enum: [none, conditions, all]
          default: none
        history_interval_s:
          type: [number, 'null']
          description: With `all`, keep an integration step only when it is at least this many seconds after the last one kept in its segment (the first step of each segment is always kept), 0 to 100. Default 0 (every step).
          minimum: 0
          maximum: 100
          default: 0
        history_format:
          type: [string, 'null']
          description: |
            `rows`: one array of values per condition or step (`History`).
            `columns`: one array per variable, with the units (`HistoryColumns`),
            what a chart takes. Default `rows`.
          enum: [rows, columns, null]
          default: rows
        history_digits:
          type: [number, 'null']
          description: Significant digits of each value, 3 to 17; 17 (the default) is every bit of the double, fewer shorten the answer (6 is ample for a chart).
          minimum: 3
          maximum: 17
          multipleOf: 1
          default: 17

    WeightsAxis:
      type: array
      description: WTL, gross weights (lb), each > 0 and at most 5,000,000.
      items:
        type: number
        exclusiveMinimum: 0
        maximum: 5000000
      minItems: 1
      maxItems: 1000
    AltitudesAxis:
      type: array
      description: HFL, runway pressure altitudes (ft), each -5000 to 40000. Default `[0]`.
      items:
        type: number
        minimum: -5000
        maximum: 40000
      minItems: 1
      maxItems: 1000
      default: [0]
    HeadwindsAxis:
      type: array
      description: VWK, headwinds (knots equivalent airspeed; negative is a tailwind), each -50 to 100. Default `[0]`.
      items:
        type: number
        minimum: -50
        maximum: 100
      minItems: 1
      maxItems: 1000
      default: [0]
    AtmospheresAxis:
      type: array
      description: 'Atmospheres, 1 to 20. Default `[{"day":"standard"}]`.'
      items:
        $ref: '#/components/schemas/Atmosphere'
      minItems: 1
      maxItems: 20

    Accuracy:
      type: object
      description: |
        How the equations are integrated. `faithful` (the default) is the 1973
        program: Gill's method at the listing's fixed steps, events by linear
        interpolation, the balance closed to 2 ft. `converged` integrates the same
        equations with an adaptive, error-controlled Dormand-Prince 5(4) method,
        finds every event (V1, VR, liftoff, nosedown, stop and the timed switches)
        by root finding, tightens the trims and closes the balance to 0.01 ft
        (docs/method.md, "Converged accuracy"). Part of the result cache key, and
        echoed (with the tolerance filled in) as `accuracy` in the response.
      additionalProperties: false
      properties:
        mode:
          type: [string, 'null']
          description: '`faithful` or `converged`. Default `faithful`.'
          enum: [faithful, converged, null]
          default: faithful
        tolerance:
          type: [number, 'null']
          description: The relative local error allowed per integration step, 1e-12 to 1e-3; only with `"mode":"converged"`. Default 1e-8.
          minimum: 1.0e-12
          maximum: 0.001
          default: 1.0e-8
      anyOf:
        - description: Converged, with or without a tolerance.
          required: [mode]
          properties:
            mode:
              const: converged
        - description: Faithful (also when `mode` is omitted), without a tolerance.
          properties:
            mode:
              const: faithful
            tolerance: false
    SiteConditions:
      type: object
      description: Namelist MAIN without the weight, which a weight-limit analysis finds (a `weight_lb` here is `422 invalid-field` at `/conditions/weight_lb`; give `min_weight_lb` and `max_weight_lb`).
      additionalProperties: false
      properties:
        runway_altitude_ft:
          oneOf:
            - $ref: '#/components/schemas/Conditions/properties/runway_altitude_ft'
            - type: 'null'
        headwind_kt:
          oneOf:
            - $ref: '#/components/schemas/Conditions/properties/headwind_kt'
            - type: 'null'
        atmosphere:
          oneOf:
            - $ref: '#/components/schemas/Atmosphere'
            - type: 'null'
          description: 'IATM, TEMF. Default `{"day":"standard"}`.'
        runway:
          $ref: '#/components/schemas/Conditions/properties/runway'
        wind:
          $ref: '#/components/schemas/Conditions/properties/wind'
        field:
          $ref: '#/components/schemas/Conditions/properties/field'
        temperature:
          $ref: '#/components/schemas/Conditions/properties/temperature'
    DeclaresTakeoffRun:
      description: Conditions (or a grid) whose runway declares `takeoff_run_available_ft`.
      required: [runway]
      properties:
        runway:
          $ref: '#/components/schemas/RunwayDeclaringTakeoffRun'
    RunwayDeclaringTakeoffRun:
      description: A runway that declares `takeoff_run_available_ft`.
      type: object
      required: [distances]
      properties:
        distances:
          type: object
          required: [takeoff_run_available_ft]
          properties:
            takeoff_run_available_ft:
              type: number
    DeclaresLandingDistance:
      description: Conditions (or a grid) whose runway declares `landing_distance_available_ft`.
      required: [runway]
      properties:
        runway:
          $ref: '#/components/schemas/RunwayDeclaringLandingDistance'
    RunwayDeclaringLandingDistance:
      description: A runway that declares `landing_distance_available_ft`.
      type: object
      required: [distances]
      properties:
        distances:
          type: object
          required: [landing_distance_available_ft]
          properties:
            landing_distance_available_ft:
              type: number
    RunwayLengthAvailable:
      type: number
      description: The runway available for the takeoff (ft), > 0; the balanced field length must be within it.
      exclusiveMinimum: 0
    LandingDistanceAvailable:
      type: number
      description: The landing distance available (ft), from the obstacle to the stop, > 0; the total landing distance must be within it.
      exclusiveMinimum: 0
    MinWeight:
      type: number
      description: The lightest weight of the search range (lb), > 0 and at most 5,000,000.
      exclusiveMinimum: 0
      maximum: 5000000
    MaxWeight:
      type: number
      description: The heaviest weight of the search range (lb), > `min_weight_lb` and at most 5,000,000.
      exclusiveMinimum: 0
      maximum: 5000000
    WeightTolerance:
      type: number
      description: The search ends when the bracket around the limit is this narrow (lb), or when the lighter end's distance is within 0.25 ft of the distance available; > 0. Default 1.
      exclusiveMinimum: 0
      default: 1
    MinClimbRate:
      type: number
      description: The least one-engine-out climb rate at liftoff (ft/min) a takeoff weight must give, when given; `liftoff.climb_rate_available_fpm` of the result. No minimum when omitted.
    SensitivitySteps:
      type: object
      description: The steps of the differences, each > 0 (docs/method.md justifies the defaults; large against the solver's own noise, small against the curvature). A step that would take a run out of the valid range makes the difference one-sided, or its figure not valid.
      additionalProperties: false
      properties:
        weight_lb:
          type: [number, 'null']
          description: The weight step (lb). Default 1000.
          exclusiveMinimum: 0
          default: 1000
        runway_altitude_ft:
          type: [number, 'null']
          description: The runway altitude step (ft). Default 500.
          exclusiveMinimum: 0
          default: 500
        temperature_F:
          type: [number, 'null']
          description: The temperature step (°F) about the day's temperature at the runway altitude. Default 5.
          exclusiveMinimum: 0
          default: 5
        headwind_kt:
          type: [number, 'null']
          description: The headwind step (kt). Default 2.
          exclusiveMinimum: 0
          default: 2
        runway_slope_percent:
          type: [number, 'null']
          description: The runway slope step (%), used with a `runway`. Default 0.5.
          exclusiveMinimum: 0
          default: 0.5
        wind_speed_kt:
          type: [number, 'null']
          description: The reported wind's speed step (kt), its direction held, used with a `wind`. Default 2.
          exclusiveMinimum: 0
          default: 2

    # ------------------------------------------------------------- requests
    # A request body is composed (allOf) of where its aircraft comes from,
    # AircraftChoice on the /v1/... routes and AircraftInPath on the
    # /v1/aircraft/{id}/... routes, and the fields of its run; each is closed
    # with unevaluatedProperties, which sees the properties of every allOf
    # branch (additionalProperties would see only its own schema's). "Exactly
    # one" and "at least one" are written with `not` rather than as oneOf or
    # anyOf branches with `properties`: Redocly's example check loses the
    # other branches' properties when a branch has such subschemas.
    AircraftChoice:
      description: The aircraft inline or by id, exactly one of the two (a null is absent).
      properties:
        aircraft:
          oneOf:
            - $ref: '#/components/schemas/AircraftDefinition'
            - type: 'null'
          description: The aircraft inline; it is stored as if posted to /v1/aircraft.
        aircraft_id:
          oneOf:
            - $ref: '#/components/schemas/AircraftIdString'
            - type: 'null'
          description: The id of a stored or built-in aircraft.
      not:
        description: Neither, or both.
        anyOf:
          - properties:
              aircraft:
                type: 'null'
              aircraft_id:
                type: 'null'
          - required: [aircraft, aircraft_id]
            properties:
              aircraft:
                not: {type: 'null'}
              aircraft_id:
                not: {type: 'null'}
    AircraftInPath:
      description: The aircraft named by the path; the body must not carry `aircraft`.
      properties:
        aircraft_id:
          oneOf:
            - $ref: '#/components/schemas/AircraftIdString'
            - type: 'null'
          description: Optional; must equal the id in the path.
    TakeoffFields:
      type: object
      description: The conditions and the takeoff rules of one takeoff.
      required: [conditions, rules]
      properties:
        conditions:
          $ref: '#/components/schemas/Conditions'
        rules:
          $ref: '#/components/schemas/TakeoffRules'
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
    LandingFields:
      type: object
      description: The conditions and the landing rules of one landing.
      required: [conditions]
      properties:
        conditions:
          $ref: '#/components/schemas/Conditions'
        rules:
          oneOf:
            - $ref: '#/components/schemas/LandingRules'
            - type: 'null'
          description: 'Default: every landing rule at its default.'
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
    HistoryOption:
      properties:
        options:
          oneOf:
            - $ref: '#/components/schemas/HistoryOptions'
            - type: 'null'
    StepsOption:
      properties:
        steps:
          oneOf:
            - $ref: '#/components/schemas/SensitivitySteps'
            - type: 'null'
    PhaseRules:
      description: At least one of `takeoff_rules` and `landing_rules`, each selecting its phase.
      properties:
        takeoff_rules:
          oneOf:
            - $ref: '#/components/schemas/TakeoffRules'
            - type: 'null'
          description: Solve a takeoff for every case (chart point) with these rules.
        landing_rules:
          oneOf:
            - $ref: '#/components/schemas/LandingRules'
            - type: 'null'
          description: Solve a landing for every case (chart point) with these rules.
      not:
        description: Both absent or null.
        properties:
          takeoff_rules:
            type: 'null'
          landing_rules:
            type: 'null'
    MatrixFields:
      type: object
      description: The axes of the grid (`weights_lb` required).
      required: [weights_lb]
      properties:
        weights_lb:
          $ref: '#/components/schemas/WeightsAxis'
        runway_altitudes_ft:
          oneOf:
            - $ref: '#/components/schemas/AltitudesAxis'
            - type: 'null'
        headwinds_kt:
          oneOf:
            - $ref: '#/components/schemas/HeadwindsAxis'
            - type: 'null'
        atmospheres:
          oneOf:
            - $ref: '#/components/schemas/AtmospheresAxis'
            - type: 'null'
        runway:
          $ref: '#/components/schemas/Conditions/properties/runway'
          description: Every case's runway (heading, slope, declared distances, surface).
        wind:
          $ref: '#/components/schemas/Conditions/properties/wind'
          description: Every case's reported wind, resolved on the runway's heading, in place of the headwind.
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
      not:
        description: A wind and a headwinds axis (give one or the other).
        required: [wind, headwinds_kt]
        properties:
          wind:
            type: object
          headwinds_kt:
            type: array
    WeightRange:
      description: The weight range a weight limit is searched in.
      required: [min_weight_lb, max_weight_lb]
      properties:
        min_weight_lb:
          $ref: '#/components/schemas/MinWeight'
        max_weight_lb:
          $ref: '#/components/schemas/MaxWeight'
        weight_tolerance_lb:
          oneOf:
            - $ref: '#/components/schemas/WeightTolerance'
            - type: 'null'
    TakeoffWeightLimitFields:
      type: object
      description: The conditions without the weight, the takeoff rules and the runway available; `options` asks for the history of the takeoff at the weight found. `runway_length_available_ft` is required unless `conditions.runway.distances.takeoff_run_available_ft` is declared, and must be absent when it is (the declared distances are then the limits).
      required: [conditions, rules]
      not:
        description: Both `runway_length_available_ft` and the runway's declared distance, or neither.
        anyOf:
          - required: [runway_length_available_ft, conditions]
            properties:
              runway_length_available_ft:
                type: number
              conditions:
                $ref: '#/components/schemas/DeclaresTakeoffRun'
          - properties:
              runway_length_available_ft:
                type: 'null'
              conditions:
                not:
                  $ref: '#/components/schemas/DeclaresTakeoffRun'
      properties:
        conditions:
          $ref: '#/components/schemas/SiteConditions'
        rules:
          $ref: '#/components/schemas/TakeoffRules'
        runway_length_available_ft:
          oneOf:
            - $ref: '#/components/schemas/RunwayLengthAvailable'
            - type: 'null'
        min_climb_rate_fpm:
          oneOf:
            - $ref: '#/components/schemas/MinClimbRate'
            - type: 'null'
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
    LandingWeightLimitFields:
      type: object
      description: The conditions without the weight, the landing rules (optional) and the landing distance available; `options` asks for the history of the landing at the weight found. `landing_distance_available_ft` is required unless `conditions.runway.distances.landing_distance_available_ft` is declared, and must be absent when it is.
      required: [conditions]
      not:
        description: Both `landing_distance_available_ft` and the runway's declared distance, or neither.
        anyOf:
          - required: [landing_distance_available_ft, conditions]
            properties:
              landing_distance_available_ft:
                type: number
              conditions:
                $ref: '#/components/schemas/DeclaresLandingDistance'
          - properties:
              landing_distance_available_ft:
                type: 'null'
              conditions:
                not:
                  $ref: '#/components/schemas/DeclaresLandingDistance'
      properties:
        conditions:
          $ref: '#/components/schemas/SiteConditions'
        rules:
          oneOf:
            - $ref: '#/components/schemas/LandingRules'
            - type: 'null'
          description: 'Default: every landing rule at its default.'
        landing_distance_available_ft:
          oneOf:
            - $ref: '#/components/schemas/LandingDistanceAvailable'
            - type: 'null'
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
    ChartsFields:
      type: object
      description: |
        The axes (`weights_lb` required), one headwind (or a reported wind on
        a runway), and optionally a distance available per phase, which needs
        that phase's rules and the weight range (the weight range only with a
        distance available). A runway that declares TORA (LDA) gives every
        curve its takeoff (landing) weight limit against its declared
        distances, when the phase's rules are given: the weight range is then
        required and the distance available must be absent.
      required: [weights_lb]
      properties:
        weights_lb:
          $ref: '#/components/schemas/WeightsAxis'
          description: The weights of every curve's points (lb), in this order.
        runway_altitudes_ft:
          oneOf:
            - $ref: '#/components/schemas/AltitudesAxis'
            - type: 'null'
        atmospheres:
          oneOf:
            - $ref: '#/components/schemas/AtmospheresAxis'
            - type: 'null'
          description: 'The temperatures of the chart: a curve per runway altitude x atmosphere. Default `[{"day":"standard"}]`.'
        headwind_kt:
          oneOf:
            - $ref: '#/components/schemas/Conditions/properties/headwind_kt'
            - type: 'null'
        runway_length_available_ft:
          oneOf:
            - $ref: '#/components/schemas/RunwayLengthAvailable'
            - type: 'null'
          description: The runway available (ft), > 0; gives every curve its takeoff weight limit. Needs `takeoff_rules`, `min_weight_lb` and `max_weight_lb`.
        landing_distance_available_ft:
          oneOf:
            - $ref: '#/components/schemas/LandingDistanceAvailable'
            - type: 'null'
          description: The landing distance available (ft), > 0; gives every curve its landing weight limit. Needs `landing_rules`, `min_weight_lb` and `max_weight_lb`.
        min_weight_lb:
          oneOf:
            - $ref: '#/components/schemas/MinWeight'
            - type: 'null'
          description: The lightest weight the weight limits search (lb); only with a distance available.
        max_weight_lb:
          oneOf:
            - $ref: '#/components/schemas/MaxWeight'
            - type: 'null'
          description: The heaviest weight the weight limits search (lb), > `min_weight_lb`; only with a distance available.
        runway:
          $ref: '#/components/schemas/Conditions/properties/runway'
          description: Every case's runway (heading, slope, declared distances, surface).
        wind:
          $ref: '#/components/schemas/Conditions/properties/wind'
          description: Every case's reported wind, resolved on the runway's heading, in place of the headwind.
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
      dependentRequired:
        runway_length_available_ft: [takeoff_rules, min_weight_lb, max_weight_lb]
        landing_distance_available_ft: [landing_rules, min_weight_lb, max_weight_lb]
      allOf:
        - not:
            description: A weight range without a distance available or a runway that declares one.
            properties:
              runway_length_available_ft: false
              landing_distance_available_ft: false
            not:
              anyOf:
                - $ref: '#/components/schemas/DeclaresTakeoffRun'
                - $ref: '#/components/schemas/DeclaresLandingDistance'
                - description: No weight range.
                  properties:
                    min_weight_lb: false
                    max_weight_lb: false
        - not:
            description: A runway length available beside a declared TORA.
            required: [runway_length_available_ft, runway]
            properties:
              runway_length_available_ft:
                type: number
              runway:
                $ref: '#/components/schemas/RunwayDeclaringTakeoffRun'
        - not:
            description: A landing distance available beside a declared LDA.
            required: [landing_distance_available_ft, runway]
            properties:
              landing_distance_available_ft:
                type: number
              runway:
                $ref: '#/components/schemas/RunwayDeclaringLandingDistance'
        - not:
            description: A declared TORA with the takeoff rules but no weight range.
            required: [takeoff_rules]
            properties:
              takeoff_rules:
                type: object
            allOf:
              - $ref: '#/components/schemas/DeclaresTakeoffRun'
              - not:
                  required: [min_weight_lb, max_weight_lb]
                  properties:
                    min_weight_lb:
                      type: number
                    max_weight_lb:
                      type: number
        - not:
            description: A declared LDA with the landing rules but no weight range.
            required: [landing_rules]
            properties:
              landing_rules:
                type: object
            allOf:
              - $ref: '#/components/schemas/DeclaresLandingDistance'
              - not:
                  required: [min_weight_lb, max_weight_lb]
                  properties:
                    min_weight_lb:
                      type: number
                    max_weight_lb:
                      type: number
        - not:
            description: A wind and a headwind (give one or the other).
            required: [wind, headwind_kt]
            properties:
              wind:
                type: object
              headwind_kt:
                type: number
    TakeoffRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/TakeoffFields'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    TakeoffByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/TakeoffFields'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    LandingRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/LandingFields'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    LandingByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/LandingFields'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    MatrixRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/MatrixFields'
        - $ref: '#/components/schemas/PhaseRules'
      unevaluatedProperties: false
    MatrixByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/MatrixFields'
        - $ref: '#/components/schemas/PhaseRules'
      unevaluatedProperties: false
    TakeoffWeightLimitRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/TakeoffWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    TakeoffWeightLimitByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/TakeoffWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    LandingWeightLimitRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/LandingWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    LandingWeightLimitByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/LandingWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
        - $ref: '#/components/schemas/HistoryOption'
      unevaluatedProperties: false
    TakeoffSensitivitiesRequest:
      type: object
      description: As TakeoffRequest without `options`, with `steps`.
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/TakeoffFields'
        - $ref: '#/components/schemas/StepsOption'
      unevaluatedProperties: false
    TakeoffSensitivitiesByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/TakeoffFields'
        - $ref: '#/components/schemas/StepsOption'
      unevaluatedProperties: false
    LandingSensitivitiesRequest:
      type: object
      description: As LandingRequest without `options`, with `steps`.
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/LandingFields'
        - $ref: '#/components/schemas/StepsOption'
      unevaluatedProperties: false
    LandingSensitivitiesByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/LandingFields'
        - $ref: '#/components/schemas/StepsOption'
      unevaluatedProperties: false
    ChartsRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/ChartsFields'
        - $ref: '#/components/schemas/PhaseRules'
      unevaluatedProperties: false
    ChartsByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/ChartsFields'
        - $ref: '#/components/schemas/PhaseRules'
      unevaluatedProperties: false

    ToldFields:
      type: object
      description: One card's inputs. The conditions' runway must declare TORA; both rule sets are the military set (milstol-1973; far-25 is `422` at `standard`).
      required: [conditions, takeoff_rules]
      properties:
        conditions:
          $ref: '#/components/schemas/Conditions'
          description: One case's conditions on the runway the card is for (its TORA declared).
        takeoff_rules:
          $ref: '#/components/schemas/TakeoffRules'
          description: The takeoff rules (`screen_height_ft` is the card's screen, 50 ft by default).
        landing_rules:
          oneOf:
            - $ref: '#/components/schemas/LandingRules'
            - type: 'null'
          description: With them, the card has its landing.
        landing_weight_lb:
          type: [number, 'null']
          description: The landing's weight (lb), > 0 and at most 5,000,000; needs `landing_rules`. Default the takeoff's.
          exclusiveMinimum: 0
          maximum: 5000000
        go_to_screen:
          type: [boolean, 'null']
          description: The minimum go speed to the screen height within TODA instead of to liftoff within TORA. Default false.
          default: false
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
      dependentRequired:
        landing_weight_lb: [landing_rules]
      not:
        $ref: '#/components/schemas/NoDeclaredTakeoffRun'
    NoDeclaredTakeoffRun:
      description: A request whose conditions' runway declares no TORA.
      properties:
        conditions:
          not:
            $ref: '#/components/schemas/DeclaresTakeoffRun'
    ToldRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/ToldFields'
      unevaluatedProperties: false
    ToldByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/ToldFields'
      unevaluatedProperties: false
    ToldWeightLimitFields:
      type: object
      description: The conditions without the weight on a runway that declares TORA, the takeoff rules (milstol-1973) and the search range; no landing (the limit is the takeoff's).
      required: [conditions, takeoff_rules]
      properties:
        conditions:
          $ref: '#/components/schemas/SiteConditions'
          description: The conditions without the weight, on a runway that declares TORA.
        takeoff_rules:
          $ref: '#/components/schemas/TakeoffRules'
        go_to_screen:
          $ref: '#/components/schemas/ToldFields/properties/go_to_screen'
        min_climb_rate_fpm:
          oneOf:
            - $ref: '#/components/schemas/MinClimbRate'
            - type: 'null'
        accuracy:
          oneOf:
            - $ref: '#/components/schemas/Accuracy'
            - type: 'null'
      not:
        $ref: '#/components/schemas/NoDeclaredTakeoffRun'
    ToldWeightLimitRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftChoice'
        - $ref: '#/components/schemas/ToldWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
      unevaluatedProperties: false
    ToldWeightLimitByIdRequest:
      type: object
      allOf:
        - $ref: '#/components/schemas/AircraftInPath'
        - $ref: '#/components/schemas/ToldWeightLimitFields'
        - $ref: '#/components/schemas/WeightRange'
      unevaluatedProperties: false
    # ------------------------------------------------------------- outputs
    AtmosphereEcho:
      description: The atmosphere solved, its day present.
      allOf:
        - $ref: '#/components/schemas/Atmosphere'
      required: [day]
    ConditionsEcho:
      description: The conditions solved, every field present.
      allOf:
        - $ref: '#/components/schemas/Conditions'
        - required: [weight_lb, runway_altitude_ft, headwind_kt, atmosphere]
          properties:
            atmosphere:
              $ref: '#/components/schemas/AtmosphereEcho'
    TakeoffRulesEcho:
      description: The takeoff rules solved, every field present.
      allOf:
        - $ref: '#/components/schemas/TakeoffRules'
        - required:
            - flap_deg
            - liftoff_speed_ratio
            - liftoff_load_factor_increment
            - rolling_friction
            - braking_friction
            - vmcg_kt
            - vmca_kt
            - rotation_rate_dps
            - reaction_time_s
            - braking_delay_s
    LandingRulesEcho:
      description: The landing rules solved, every field present.
      allOf:
        - $ref: '#/components/schemas/LandingRules'
        - required:
            - flap_deg
            - obstacle_height_ft
            - rotation_rate_dps
            - brake_delay_s
            - dumper_delay_s
            - reverse_delay_s
            - approach_speed_ratio
            - obstacle_load_factor_increment
            - touchdown_load_factor_increment
            - rolling_friction
            - braking_friction
            - glide_slope_deg
            - max_sink_rate_fps
            - vmcg_kt
            - vmca_kt
    Warning:
      type: object
      description: |
        Something the run reported. `code` is stable; `message` is the 1973
        program's words where it printed any. Codes: FIELD_BALANCED,
        FIELD_NOT_BALANCED, BALANCE_DIVERGED, VLO_INCREASED, VLO_INCREASED_FOR_VR,
        LIFTOFF_ATTITUDE_NEGATIVE, LIFTOFF_SPEED_NOT_FOUND,
        ROTATION_SPEED_NOT_FOUND, VAP_INCREASED, GAMMA_RESET, GAMMA_NOT_NEGATIVE,
        NOSEWHEEL_FIRST, APPROACH_SPEED_NOT_FOUND, LIFT_DUMPERS_DEPLOYED,
        BRAKES_ON, REVERSE_THRUST_ON, STALL_SPEED_NOT_CONVERGED, TRIM_SINGULAR,
        TRIM_NOT_CONVERGED, THROTTLE_ABOVE_MAX, THROTTLE_BELOW_IDLE, TAILWIND,
        INTEGRATION_LIMIT, DEADLINE_EXCEEDED, HISTORY_TRUNCATED, NON_FINITE_STATE;
        past liftoff and under far-25: SCREEN_NOT_REACHED, LIFTOFF_NOT_REACHED,
        TAIL_STRIKE, NO_FAR25_TAKEOFF, DRY_LANDING_FAILED,
        BRAKED_STOP_NOT_DECELERATING, V1_AT_VR, V1_BELOW_VMCG, V1_LIMITED,
        V1_OUTSIDE_RANGE, V1_RANGE_EMPTY, V1_RANGE_UNDEFINED, VR_FROM_FORMULA,
        VR_RAISED.
      additionalProperties: false
      required: [code, severity, message]
      properties:
        code:
          type: string
          pattern: '^[A-Z0-9_]+$'
        severity:
          type: string
          description: '`info` (a step of the method), `warning` (a result to look at), `error` (the run stopped).'
          enum: [info, warning, error]
        message:
          type: string
    History:
      type: object
      description: |
        The printed conditions and, with `"history":"all"`, the integration steps,
        as columns and rows (report Tables 4-8 and 4-9). Each row has one value per
        column, in column order.
      additionalProperties: false
      required: [columns, segments, rows]
      properties:
        columns:
          type: array
          description: The names of the row values, with units.
          const:
            - segment
            - iteration
            - integration_step
            - time_s
            - distance_ft
            - height_ft
            - airspeed_kt
            - rate_of_climb_fpm
            - theta_deg
            - alpha_deg
            - gamma_deg
            - theta_dot_dps
            - normal_accel_fps2
            - tangential_accel_fps2
            - cl
            - cd
            - lift_lb
            - drag_lb
            - thrust_lb
            - thrust_alpha_deg
            - throttle
            - altitude_ft
            - flap_deg
            - weight_lb
        segments:
          type: object
          description: 'What each segment number (the listing''s ISEG) means, for this phase: `{"1": "liftoff alpha", ...}`.'
          propertyNames:
            pattern: '^[0-9]+$'
          additionalProperties:
            type: string
        rows:
          type: array
          items:
            $ref: '#/components/schemas/HistoryRow'
    HistoryColumns:
      type: object
      description: |
        The same history with `"history_format": "columns"`: one array per
        variable (`series[i]` holds the values of `columns[i]`, one per
        condition or step, in order), with each variable's unit.
      additionalProperties: false
      required: [columns, units, segments, series]
      properties:
        columns:
          $ref: '#/components/schemas/History/properties/columns'
        units:
          type: array
          description: The unit of each column (`s`, `ft`, `kt`, `ft/min`, `deg`, `deg/s`, `ft/s2`, `lb`; empty for a count, a flag or a coefficient).
          items:
            type: string
          minItems: 24
          maxItems: 24
        segments:
          $ref: '#/components/schemas/History/properties/segments'
        series:
          type: array
          minItems: 24
          maxItems: 24
          items:
            type: array
            items:
              type: [number, boolean, 'null']
    HistoryRow:
      type: array
      description: |
        One condition or integration step: segment (ISEG), iteration (balancing
        iteration for the takeoff, approach try for the landing),
        integration_step (false for a printed condition), time_s, distance_ft,
        height_ft, airspeed_kt (true airspeed), rate_of_climb_fpm, theta_deg (pitch
        attitude), alpha_deg (angle of attack), gamma_deg (flight path angle),
        theta_dot_dps (pitch rate), normal_accel_fps2, tangential_accel_fps2, cl,
        cd, lift_lb, drag_lb, thrust_lb, thrust_alpha_deg (thrust line angle),
        throttle (ratio of maximum thrust), altitude_ft (pressure altitude),
        flap_deg, weight_lb.
      prefixItems:
        - type: integer
        - type: integer
        - type: boolean
      items:
        type: number
      minItems: 24
      maxItems: 24
    RunwayReport:
      type: object
      description: What the runway and environment inputs came to; present when any was given, or under a rule set other than milstol-1973.
      properties:
        pressure_altitude_ft:
          type: [number, 'null']
          description: 'The runway''s pressure altitude as the run used it (ft).'
        temperature_F:
          type: [number, 'null']
          description: 'At the runway (deg F).'
        slope_percent: {type: [number, 'null']}
        wind:
          type: object
          description: The reported wind's components on the runway, unfactored (true kt; tailwind and crosswind from the left negative).
          properties:
            headwind_kt: {type: [number, 'null']}
            crosswind_kt: {type: [number, 'null']}
            gust_headwind_kt: {type: [number, 'null']}
            gust_crosswind_kt: {type: [number, 'null']}
        headwind_used_kt:
          type: [number, 'null']
          description: 'Along the runway after the rule set''s wind factors.'
        headwind_is_true:
          type: boolean
          description: 'True knots (from a wind), or the equivalent knots of headwind_kt.'
        crosswind_limit_kt:
          type: [number, 'null']
          description: 'The aircraft''s max_crosswind_kt.'
        crosswind_within_limit:
          type: boolean
          description: 'The larger of the steady and gust crosswinds against it.'
        braking_source:
          type: string
          description: 'What set the braking coefficient: rules, explicit, rcam N, rcr N, dry, wet (FAR 25.109(c)).'
        braking_friction:
          type: [number, 'null']
          description: 'The coefficient; with the wet curve, its dry cap.'
        wet_braking_curve:
          type: boolean
          description: 'FAR 25.109(c): the coefficient falls with ground speed.'
        tire_pressure_psi: {type: [number, 'null']}
        antiskid_efficiency: {type: [number, 'null']}
        wet:
          type: boolean
          description: 'Not dry, for the rules.'
        declared_distances:
          type: object
          properties:
            takeoff_run_available_ft: {type: [number, 'null']}
            takeoff_distance_available_ft: {type: [number, 'null']}
            accelerate_stop_distance_available_ft: {type: [number, 'null']}
            landing_distance_available_ft: {type: [number, 'null']}
    ScreenPoint:
      type: object
      properties:
        height_ft:
          type: [number, 'null']
          description: 'Above the runway surface.'
        distance_ft:
          type: [number, 'null']
          description: 'From brake release, along the runway.'
        time_s:
          type: [number, 'null']
          description: 'From brake release.'
        airspeed_kt:
          type: [number, 'null']
          description: 'True airspeed (at the screen, V2 achieved).'
        climb_gradient_percent:
          type: [number, 'null']
          description: 'The flight path''s, in the air mass.'
    TakeoffPath:
      type: object
      description: One takeoff from brake release past liftoff to the screen height (docs/method.md, "Past liftoff").
      properties:
        engine_out: {type: boolean}
        reached_screen:
          type: boolean
          description: 'False when the climb did not reach the screen (a warning says why).'
        v1_kt:
          type: [number, 'null']
          description: 'The engine failure speed (engine out only).'
        vr_kt: {type: [number, 'null']}
        liftoff_speed_kt: {type: [number, 'null']}
        liftoff_distance_ft: {type: [number, 'null']}
        liftoff_time_s: {type: [number, 'null']}
        climb_attitude_deg:
          type: [number, 'null']
          description: 'The attitude the pitch law holds, above the horizon.'
        screen: {$ref: '#/components/schemas/ScreenPoint'}
        at_35_ft:
          $ref: '#/components/schemas/ScreenPoint'
          description: 'With a screen below 35 ft: the 35 ft point, where FAR 25.107 reads V2.'
    DistanceCheck:
      type: object
      properties:
        required_ft: {type: [number, 'null']}
        available_ft: {type: [number, 'null']}
        fits: {type: boolean}
    SpeedMarginCheck:
      type: object
      description: A speed against its stall and control margins (FAR 25.107(b)-(c), 25.125(b)).
      properties:
        speed_kt: {type: [number, 'null']}
        reference_stall_speed_kt:
          type: [number, 'null']
          description: 'VSR, the power-off 1 g stall speed (FAR 25.103).'
        stall_margin: {type: [number, 'null']}
        vmc_kt: {type: [number, 'null']}
        vmc_margin: {type: [number, 'null']}
        minimum_kt: {type: [number, 'null']}
        meets_stall_margin: {type: boolean}
        meets_vmc_margin: {type: boolean}
    Far25Takeoff:
      type: object
      description: The far-25 takeoff at the chosen V1 (14 CFR 25.109, 25.111, 25.113, 25.121; docs/method.md, "far-25").
      properties:
        v1_choice: {type: string, enum: [balanced, lowest, highest, given]}
        v1_kt: {type: [number, 'null']}
        v1_bound:
          type: string
          enum: [none, vmcg, vr]
          description: 'Where V1 came to rest.'
        balanced_v1_kt: {type: [number, 'null']}
        balanced_field_length_ft: {type: [number, 'null']}
        balanced_v1_bound: {type: string, enum: [none, vmcg, vr]}
        screen_height_ft: {type: [number, 'null']}
        reverse_thrust_credited:
          type: boolean
          description: 'Not on a dry runway (FAR 25.109(f)).'
        v1_credit_ft:
          type: [number, 'null']
          description: '2 s at V1, in each accelerate-stop distance (FAR 25.109(a)).'
        accelerate_stop:
          type: object
          properties:
            engine_out_ft: {type: [number, 'null']}
            all_engines_ft: {type: [number, 'null']}
            distance_ft:
              type: [number, 'null']
              description: 'The larger governs.'
            stop_engine_out_ft: {type: [number, 'null']}
            stop_all_engines_ft: {type: [number, 'null']}
        takeoff_distance:
          type: object
          properties:
            engine_out_ft: {type: [number, 'null']}
            all_engines_factored_ft:
              type: [number, 'null']
              description: '1.15 x the all-engines distance to the screen (FAR 25.113(a)(2)).'
            distance_ft: {type: [number, 'null']}
        takeoff_run:
          type: object
          properties:
            engine_out_ft: {type: [number, 'null']}
            all_engines_factored_ft: {type: [number, 'null']}
            distance_ft:
              type: [number, 'null']
              description: 'With a clearway, to the midpoint between liftoff and the screen (FAR 25.113(b)); without one, the takeoff distance.'
        dry_runway_takeoff_distance_ft:
          type: [number, 'null']
          description: 'On a wet runway, the dry runway''s (a floor, FAR 25.113(b)(1)).'
        v1_range:
          type: object
          description: The V1s at which ASD <= ASDA, TOD <= TODA and TOR <= TORA all hold.
          properties:
            exists: {type: boolean}
            lowest_kt: {type: [number, 'null']}
            highest_kt: {type: [number, 'null']}
            lowest_set_by: {type: string}
            highest_set_by: {type: string}
        declared_distance_checks:
          type: object
          properties:
            takeoff_run_available: {$ref: '#/components/schemas/DistanceCheck'}
            takeoff_distance_available: {$ref: '#/components/schemas/DistanceCheck'}
            accelerate_stop_distance_available: {$ref: '#/components/schemas/DistanceCheck'}
        fits_declared_distances: {type: boolean}
        second_segment:
          type: object
          description: The engine-out climb gradient at V2 against 2.4 / 2.7 / 3.0 % for 2 / 3 / 4 engines (FAR 25.121(b)).
          properties:
            speed_kt: {type: [number, 'null']}
            gradient_percent: {type: [number, 'null']}
            required_percent: {type: [number, 'null']}
            meets: {type: boolean}
        v2: {$ref: '#/components/schemas/SpeedMarginCheck'}
    Far25Landing:
      type: object
      description: The far-25 landing from the screen height (14 CFR 25.125) with the operating factors of 14 CFR 121.195.
      properties:
        screen_height_ft: {type: [number, 'null']}
        flare: {type: boolean}
        glide_distance_ft: {type: [number, 'null']}
        flare_distance_ft: {type: [number, 'null']}
        flare_time_s: {type: [number, 'null']}
        touchdown_airspeed_kt: {type: [number, 'null']}
        touchdown_sink_rate_fps: {type: [number, 'null']}
        landing_distance_ft:
          type: [number, 'null']
          description: 'Screen to rest, on the reported surface.'
        dry_landing_distance_ft: {type: [number, 'null']}
        operating_factor:
          type: [number, 'null']
          description: '1 / 0.6, and 1.15 more when wet (14 CFR 121.195(b), (d)).'
        required_landing_distance_ft: {type: [number, 'null']}
        reverse_thrust_credited: {type: boolean}
        landing_distance_available: {$ref: '#/components/schemas/DistanceCheck'}
        vref: {$ref: '#/components/schemas/SpeedMarginCheck'}

    TakeoffResult:
      type: object
      description: The balanced-field takeoff (report Table 4-8 summary).
      additionalProperties: false
      required:
        - status
        - balanced
        - v1_kt
        - vr_kt
        - vlof_kt
        - vstall_kt
        - vmcg_kt
        - vmca_kt
        - balanced_field_length_ft
        - continued_distance_ft
        - continued_time_s
        - aborted_distance_ft
        - aborted_time_s
        - segments
        - balance_iterations
        - liftoff
        - stall_iterations
        - warnings
      properties:
        status:
          type: string
          description: |
            `balanced` (continued and aborted distances within 2 ft),
            `balanced_at_vmcg` (V1 = VMCG and the abort is the shorter: balanced by
            definition), `not_balanced` (20 balancing iterations without closing),
            `liftoff_attitude_negative`, `liftoff_speed_not_found`, `trim_failed`,
            `integration_limit`, `deadline_exceeded`, `screen_not_reached` (far-25 or
            a screen height: the engine-out climb does not reach it). Other than the
            first two, the figures are those reached when the run stopped; see
            `warnings`.
          enum:
            - balanced
            - balanced_at_vmcg
            - not_balanced
            - liftoff_attitude_negative
            - liftoff_speed_not_found
            - trim_failed
            - integration_limit
            - deadline_exceeded
            - screen_not_reached
        balanced:
          type: boolean
          description: True for `balanced` and `balanced_at_vmcg`.
        v1_kt:
          type: [number, 'null']
          description: V1, the engine failure speed (kt, true airspeed).
        vr_kt:
          type: [number, 'null']
          description: VR, the rotation speed (kt).
        vlof_kt:
          type: [number, 'null']
          description: VLOF (VLO), the liftoff speed (kt).
        vstall_kt:
          type: [number, 'null']
          description: VSTALL, the stall speed at the takeoff flap (kt).
        vmcg_kt:
          type: [number, 'null']
          description: VMCG, the minimum control speed on the ground used (kt).
        vmca_kt:
          type: [number, 'null']
          description: VMCA, the minimum control speed in the air used (kt).
        balanced_field_length_ft:
          type: [number, 'null']
          description: The balanced field length (ft), the larger of the continued and aborted distances.
        continued_distance_ft:
          type: [number, 'null']
          description: V=0 to liftoff with an engine failed at V1 (ft).
        continued_time_s:
          type: [number, 'null']
          description: Its time (s).
        aborted_distance_ft:
          type: [number, 'null']
          description: V=0 to V1, then to a stop (ft).
        aborted_time_s:
          type: [number, 'null']
          description: Its time (s).
        segments:
          type: object
          additionalProperties: false
          required:
            - ground_run_to_v1_ft
            - ground_run_to_v1_s
            - v1_to_vr_ft
            - v1_to_vr_s
            - rotation_ft
            - rotation_s
            - stop_from_v1_ft
            - stop_from_v1_s
          properties:
            ground_run_to_v1_ft:
              type: [number, 'null']
              description: SEG1, V=0 to V1, all engines (ft).
            ground_run_to_v1_s:
              type: [number, 'null']
              description: TIME1 (s).
            v1_to_vr_ft:
              type: [number, 'null']
              description: SEG3, V1 to VR, engine out (ft).
            v1_to_vr_s:
              type: [number, 'null']
              description: TIME3 (s).
            rotation_ft:
              type: [number, 'null']
              description: SEG2, VR to liftoff, rotating (ft).
            rotation_s:
              type: [number, 'null']
              description: TIME2 (s).
            stop_from_v1_ft:
              type: [number, 'null']
              description: 'SEG5, V1 to a stop: reaction time, braking delay, braking (ft).'
            stop_from_v1_s:
              type: [number, 'null']
              description: TIME5 (s).
        balance_iterations:
          type: integer
          description: IBAL, the V1 balancing iterations (at most 20).
          minimum: 0
        liftoff:
          type: object
          additionalProperties: false
          required: [alpha_deg, cl, cd, speed_factor, speed_reference, climb_rate_available_fpm]
          properties:
            alpha_deg:
              type: [number, 'null']
              description: Angle of attack at liftoff (deg).
            cl:
              type: [number, 'null']
              description: Lift coefficient at liftoff.
            cd:
              type: [number, 'null']
              description: Drag coefficient at liftoff.
            speed_factor:
              type: [number, 'null']
              description: VLOF over the reference speed (VSC, raised when the liftoff alpha would touch the ground).
            speed_reference:
              type: string
              description: 'ILOF: the speed VLOF is a multiple of, `vmca` or `vstall` (the higher governs).'
              enum: [vmca, vstall]
            climb_rate_available_fpm:
              type: [number, 'null']
              description: Rate of climb available at liftoff with one engine out (ft/min).
        stall_iterations:
          type: integer
          description: Stall speed iterations.
          minimum: 0
        warnings:
          type: array
          items:
            $ref: '#/components/schemas/Warning'
        history:
          oneOf:
            - $ref: '#/components/schemas/History'
            - $ref: '#/components/schemas/HistoryColumns'
          description: 'Only with `"options":{"history":"conditions"}` or `"all"`. Segments: 1 liftoff alpha, 2 VLO increased to avoid ground contact, 3 R/C available at liftoff one engine out, 4 VLO to VR integration step, 5 conditions after VLO to VR, 6 VR to V1 integration step, 7 conditions after VR to V1, 8 V1 to stop integration step, 9 conditions after V1 to stop, 10 V=0 to V1 integration step, 11 conditions after the ground run to V1.'
        runway:
          $ref: '#/components/schemas/RunwayReport'
        engine_out_path:
          $ref: '#/components/schemas/TakeoffPath'
          description: 'With a screen height (far-25, or screen_height_ft given): from brake release, engine out at V1, past liftoff to the screen.'
        all_engines_path:
          $ref: '#/components/schemas/TakeoffPath'
          description: The same with all engines (the 1.15 factor's distance before the factor).
        far25:
          $ref: '#/components/schemas/Far25Takeoff'
    LandingResult:
      type: object
      description: The no-flare landing (report Table 4-9 summary).
      additionalProperties: false
      required:
        - status
        - approach_speed_kt
        - stall_speed_kt
        - approach_speed_factor
        - glide_slope_deg
        - touchdown
        - obstacle
        - air_distance_ft
        - air_time_s
        - ground_distance_ft
        - ground_time_s
        - total_distance_ft
        - total_time_s
        - segments
        - stall_iterations
        - warnings
      properties:
        status:
          type: string
          description: |
            `ok`; `nosewheel_first` (pitch attitude below zero at touchdown),
            `gamma_not_negative` (no descending approach meets the rules),
            `approach_speed_not_found` (the alpha or attitude limits cannot be
            met), `trim_failed`, `integration_limit`, `deadline_exceeded`. Other
            than `ok`, the figures are those reached when the run stopped; see
            `warnings`.
          enum:
            - ok
            - nosewheel_first
            - gamma_not_negative
            - approach_speed_not_found
            - trim_failed
            - integration_limit
            - deadline_exceeded
        approach_speed_kt:
          type: [number, 'null']
          description: VAPF, the approach speed (kt, true airspeed).
        stall_speed_kt:
          type: [number, 'null']
          description: VSF, the stall speed at the landing flap (kt).
        approach_speed_factor:
          type: [number, 'null']
          description: APV, the approach speed over the stall speed (APR, raised when the limits require it).
        glide_slope_deg:
          type: [number, 'null']
          description: GAMMA flown (deg); shallower than asked when the sink rate limit RS required it (warning GAMMA_RESET).
        touchdown:
          type: object
          additionalProperties: false
          required: [alpha_deg, theta_deg, sink_rate_fpm, throttle, climb_rate_available_fpm]
          properties:
            alpha_deg:
              type: [number, 'null']
              description: Angle of attack at touchdown (deg).
            theta_deg:
              type: [number, 'null']
              description: Pitch attitude at touchdown (deg).
            sink_rate_fpm:
              type: [number, 'null']
              description: Rate of climb at touchdown (ft/min; negative, descending).
            throttle:
              type: [number, 'null']
              description: Throttle setting on the approach, a ratio of maximum thrust.
            climb_rate_available_fpm:
              type: [number, 'null']
              description: Rate of climb available at touchdown with one engine out (ft/min).
        obstacle:
          type: object
          additionalProperties: false
          required: [alpha_deg, climb_rate_available_fpm]
          properties:
            alpha_deg:
              type: [number, 'null']
              description: Angle of attack at the obstacle (deg).
            climb_rate_available_fpm:
              type: [number, 'null']
              description: Rate of climb available at the obstacle with one engine out (ft/min).
        air_distance_ft:
          type: [number, 'null']
          description: Obstacle to touchdown (ft).
        air_time_s:
          type: [number, 'null']
          description: Its time (s).
        ground_distance_ft:
          type: [number, 'null']
          description: Touchdown to a stop (ft), the nosedown and braking segments.
        ground_time_s:
          type: [number, 'null']
          description: Its time (s).
        total_distance_ft:
          type: [number, 'null']
          description: Obstacle to a stop (ft), the landing distance.
        total_time_s:
          type: [number, 'null']
          description: Its time (s).
        segments:
          type: object
          additionalProperties: false
          required:
            - nosedown_distance_ft
            - nosedown_time_s
            - nosedown_speed_kt
            - braking_distance_ft
            - braking_time_s
          properties:
            nosedown_distance_ft:
              type: [number, 'null']
              description: Touchdown to nosewheel contact (ft).
            nosedown_time_s:
              type: [number, 'null']
              description: Its time (s).
            nosedown_speed_kt:
              type: [number, 'null']
              description: Speed at nosewheel contact (kt).
            braking_distance_ft:
              type: [number, 'null']
              description: Nosewheel contact to a stop, with dumpers, brakes and reverse thrust as the delays allow (ft).
            braking_time_s:
              type: [number, 'null']
              description: Its time (s).
        stall_iterations:
          type: integer
          description: Stall speed iterations.
          minimum: 0
        warnings:
          type: array
          items:
            $ref: '#/components/schemas/Warning'
        history:
          oneOf:
            - $ref: '#/components/schemas/History'
            - $ref: '#/components/schemas/HistoryColumns'
          description: 'Only with `"options":{"history":"conditions"}` or `"all"`. Segments: 1 touchdown alpha, 2 R/C available at touchdown one engine out, 3 obstacle alpha, 4 R/C available at the obstacle one engine out, 5 obstacle to touchdown, 6 touchdown to nosedown integration step, 7 conditions at nosedown, 8 nosedown to stop integration step, 9 conditions at stop.'
        runway:
          $ref: '#/components/schemas/RunwayReport'
        far25:
          $ref: '#/components/schemas/Far25Landing'
    TakeoffResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, conditions, rules, result]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/ConditionsEcho'
        rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
        result:
          $ref: '#/components/schemas/TakeoffResult'
    LandingResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, conditions, rules, result]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/ConditionsEcho'
        rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        result:
          $ref: '#/components/schemas/LandingResult'
    MatrixCase:
      type: object
      description: One case of a grid or deck run, its conditions and its results (without history).
      additionalProperties: false
      required: [weight_lb, runway_altitude_ft, headwind_kt, atmosphere]
      properties:
        weight_lb:
          type: number
          description: WT (lb).
        runway_altitude_ft:
          type: number
          description: HF (ft).
        headwind_kt:
          type: number
          description: VWK (kt).
        atmosphere:
          $ref: '#/components/schemas/AtmosphereEcho'
        runway:
          $ref: '#/components/schemas/Conditions/properties/runway'
        wind:
          $ref: '#/components/schemas/Conditions/properties/wind'
        takeoff:
          $ref: '#/components/schemas/TakeoffResult'
        landing:
          $ref: '#/components/schemas/LandingResult'
    MatrixResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, count, cases]
      properties:
        aircraft_id:
          type: string
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        count:
          type: integer
          description: The number of cases.
          minimum: 1
        takeoff_rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
        landing_rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        cases:
          type: array
          description: Atmosphere outermost, then headwind, runway altitude, weight fastest.
          items:
            $ref: '#/components/schemas/MatrixCase'
    AccuracyEcho:
      description: The accuracy solved with, the tolerance filled in for `converged`.
      oneOf:
        - type: object
          additionalProperties: false
          required: [mode]
          properties:
            mode:
              const: faithful
        - type: object
          additionalProperties: false
          required: [mode, tolerance]
          properties:
            mode:
              const: converged
            tolerance:
              type: number
              minimum: 1.0e-12
              maximum: 0.001
    SiteConditionsEcho:
      description: The conditions searched at, every field present.
      allOf:
        - $ref: '#/components/schemas/SiteConditions'
        - required: [runway_altitude_ft, headwind_kt, atmosphere]
          properties:
            atmosphere:
              $ref: '#/components/schemas/AtmosphereEcho'
    CardSpeed:
      type: object
      description: A speed as computed (`kt`, knots true airspeed) and as the card prints it (`card_kt`, whole knots rounded to the figure's safe side, docs/method.md "TOLD").
      additionalProperties: false
      required: [kt, card_kt]
      properties:
        kt: {type: [number, 'null']}
        card_kt: {type: [number, 'null']}
    CardDistance:
      type: object
      description: A distance as computed (`ft`) and as the card prints it (`card_ft`, up to the next 10 ft).
      additionalProperties: false
      required: [ft, card_ft]
      properties:
        ft: {type: [number, 'null']}
        card_ft: {type: [number, 'null']}
    ToldTakeoff:
      type: object
      description: The takeoff half of the card (docs/method.md, "TOLD", defines each figure).
      additionalProperties: false
      required: [status, vmcg, vmca, critical_engine_failure_speed, rotation_speed, liftoff_speed, climb_out_speed, critical_field_length, critical_field_length_check, refusal, minimum_go, brake_energy, decision, acceleration_check, tire_speed, engine_out_climb, screen_height_ft, all_engines_ground_run, all_engines_to_screen, engine_out_to_liftoff, reference_zero]
      properties:
        status:
          $ref: '#/components/schemas/TakeoffResult/properties/status'
          description: The 1973 balanced-field run's status.
        vmcg: {$ref: '#/components/schemas/CardSpeed'}
        vmca: {$ref: '#/components/schemas/CardSpeed'}
        critical_engine_failure_speed:
          $ref: '#/components/schemas/CardSpeed'
          description: The critical field length's V1 (the balanced engine failure speed), nearest knot.
        rotation_speed: {$ref: '#/components/schemas/CardSpeed'}
        liftoff_speed:
          $ref: '#/components/schemas/CardSpeed'
          description: VLOF, engine out.
        climb_out_speed:
          $ref: '#/components/schemas/CardSpeed'
          description: At the screen height, all engines.
        critical_field_length:
          $ref: '#/components/schemas/CardDistance'
          description: The 1973 balanced field length (the military critical field length).
        critical_field_length_check:
          $ref: '#/components/schemas/DistanceCheck'
          description: Against TORA.
        refusal:
          type: object
          additionalProperties: false
          required: [status, speed, accelerate_stop_distance_ft, available_ft, stop_time_s]
          properties:
            status:
              type: string
              description: '`found`: the highest speed from which the abort stops within ASDA; `above_liftoff_speed`: it stops even from VLOF, the speed given is VLOF.'
              enum: [found, above_liftoff_speed]
            speed:
              $ref: '#/components/schemas/CardSpeed'
              description: Rounded down.
            accelerate_stop_distance_ft: {type: [number, 'null'], description: 'From brake release to rest, aborting at the speed (ft).'}
            available_ft: {type: [number, 'null'], description: ASDA (ft).}
            stop_time_s: {type: [number, 'null'], description: 'From the speed to rest (s).'}
        minimum_go:
          type: object
          additionalProperties: false
          required: [status, speed, go_distance_ft, available_ft, to_screen]
          properties:
            status:
              type: string
              description: '`found`; `from_brake_release` (the go fits with the engine failed at brake release: the speed is the airspeed there); `above_rotation_speed` (no failure speed up to VR fits: no speed); `screen_not_reached` (to the screen, the engine-out climb does not get there: no speed).'
              enum: [found, from_brake_release, above_rotation_speed, screen_not_reached]
            speed:
              oneOf:
                - $ref: '#/components/schemas/CardSpeed'
                - type: 'null'
              description: Rounded up; null without a speed.
            go_distance_ft: {type: [number, 'null'], description: 'Brake release to liftoff (or to the screen), the engine failing at the speed (ft); null without a speed.'}
            available_ft: {type: [number, 'null'], description: 'TORA, or TODA to the screen (ft).'}
            to_screen: {type: boolean}
        brake_energy:
          type: object
          additionalProperties: false
          required: [status, speed]
          properties:
            status:
              type: string
              description: '`found`; `above_liftoff_speed` (within the limit even from VLOF: the speed is VLOF); `not_given` (the aircraft has no `brakes_and_tires` energy limit: no speed, and no other field).'
              enum: [found, above_liftoff_speed, not_given]
            speed:
              oneOf:
                - $ref: '#/components/schemas/CardSpeed'
                - type: 'null'
              description: VB, rounded down; null when `not_given`.
            energy_per_brake_ft_lb: {type: [number, 'null'], description: 'Absorbed by each brake aborting from VB (ft-lb).'}
            limit_per_brake_ft_lb: {type: [number, 'null']}
            braked_wheels: {type: integer}
            energy_at_vmcg_per_brake_ft_lb: {type: [number, 'null'], description: 'The same aborting from VMCG (ft-lb): a limit below it leaves no S1.'}
        decision:
          type: object
          additionalProperties: false
          required: [status, s1, lower, upper, lower_set_by, upper_set_by, shortfall_kt]
          properties:
            status:
              type: string
              description: '`exists`: max(VMCG, minimum go speed) <= min(refusal, VR, brake-energy speed); `none`: the lower bound exceeds the upper by `shortfall_kt`; `no_go_speed`: no failure speed up to VR lets the go fit (the lower bound is at least VR, `shortfall_kt` a least value).'
              enum: [exists, none, no_go_speed]
            s1:
              oneOf:
                - $ref: '#/components/schemas/CardSpeed'
                - type: 'null'
              description: The decision speed, the top of its window (rounded down); null without one.
            lower:
              $ref: '#/components/schemas/CardSpeed'
              description: max(VMCG, minimum go speed), rounded up.
            upper:
              $ref: '#/components/schemas/CardSpeed'
              description: min(refusal speed, VR, brake-energy speed), rounded down.
            lower_set_by: {type: string, enum: [vmcg, minimum_go_speed]}
            upper_set_by: {type: string, enum: [refusal_speed, rotation_speed, brake_energy_speed]}
            shortfall_kt: {type: [number, 'null'], description: 'lower - upper without an S1 (kt), else 0.'}
        acceleration_check:
          description: With an S1; null without.
          oneOf:
            - type: 'null'
            - type: object
              additionalProperties: false
              required: [speed_kt, distance, time_s]
              properties:
                speed_kt: {type: number, description: 'The check speed: 5 kt x floor((card S1 - 10) / 5).'}
                distance:
                  $ref: '#/components/schemas/CardDistance'
                  description: From brake release, all engines, to the check speed; rounded up.
                time_s: {type: [number, 'null']}
        tire_speed:
          description: With the aircraft's tire speed limit; null without.
          oneOf:
            - type: 'null'
            - type: object
              additionalProperties: false
              required: [ground_speed_kt, limit_kt, within]
              properties:
                ground_speed_kt: {type: [number, 'null'], description: 'The highest liftoff ground speed, engine out and all engines (kt).'}
                limit_kt: {type: [number, 'null']}
                within: {type: boolean}
        engine_out_climb:
          type: object
          additionalProperties: false
          required: [speed_kt, gradient_percent, climb_rate_fpm, climbs]
          properties:
            speed_kt: {type: [number, 'null'], description: VLOF (kt).}
            gradient_percent: {type: [number, 'null'], description: 'Steady, critical engine out, takeoff thrust and flaps (%).'}
            climb_rate_fpm: {type: [number, 'null']}
            climbs: {type: boolean, description: The gradient is positive.}
        screen_height_ft: {type: [number, 'null']}
        all_engines_ground_run:
          $ref: '#/components/schemas/CardDistance'
          description: Brake release to liftoff, all engines.
        all_engines_to_screen:
          description: Brake release to the screen height, all engines; null when the climb does not get there.
          oneOf:
            - $ref: '#/components/schemas/CardDistance'
            - type: 'null'
        engine_out_to_liftoff:
          description: Brake release to liftoff, the engine failing at S1; null without an S1.
          oneOf:
            - $ref: '#/components/schemas/CardDistance'
            - type: 'null'
        reference_zero:
          description: The point below the aircraft at the screen height, the engine failing at S1; null when the climb does not get there.
          oneOf:
            - $ref: '#/components/schemas/CardDistance'
            - type: 'null'
    ToldLanding:
      type: object
      description: The landing half of the card (the 1973 no-flare landing).
      additionalProperties: false
      required: [status, weight_lb, approach_speed, touchdown_speed, air_distance, ground_distance, total_distance, total_check, against_declared_lda, go_around_climb_rate_obstacle_fpm, go_around_climb_rate_touchdown_fpm]
      properties:
        status:
          $ref: '#/components/schemas/LandingResult/properties/status'
        weight_lb: {type: [number, 'null']}
        approach_speed:
          $ref: '#/components/schemas/CardSpeed'
          description: Rounded up.
        touchdown_speed:
          $ref: '#/components/schemas/CardSpeed'
          description: The 1973 landing has no flare; the approach speed, nearest.
        air_distance: {$ref: '#/components/schemas/CardDistance'}
        ground_distance: {$ref: '#/components/schemas/CardDistance'}
        total_distance:
          $ref: '#/components/schemas/CardDistance'
          description: From the obstacle height of the rules (50 ft) to the stop.
        total_check:
          $ref: '#/components/schemas/DistanceCheck'
          description: Against LDA, or TORA when no LDA is declared.
        against_declared_lda: {type: boolean}
        go_around_climb_rate_obstacle_fpm: {type: [number, 'null'], description: 'Engine-out climb rate available at the obstacle (ft/min): the go-around reference (the rules define no landing refusal speed).'}
        go_around_climb_rate_touchdown_fpm: {type: [number, 'null']}
    ToldCard:
      type: object
      additionalProperties: false
      required: [status, weight_lb, takeoff, warnings, equation_evaluations]
      properties:
        status:
          type: string
          description: '`ok`: every takeoff figure computed and an S1 exists; `no_decision_speed`: computed, without an S1 (`takeoff.decision.shortfall_kt`); `takeoff_not_solved`: the balanced-field run or a card run failed (the warnings say why; the figures are not to be read); `deadline_exceeded`.'
          enum: [ok, no_decision_speed, takeoff_not_solved, deadline_exceeded]
        weight_lb: {type: [number, 'null']}
        takeoff: {$ref: '#/components/schemas/ToldTakeoff'}
        landing: {$ref: '#/components/schemas/ToldLanding'}
        runway: {$ref: '#/components/schemas/RunwayReport'}
        warnings:
          type: array
          items:
            $ref: '#/components/schemas/Warning'
        equation_evaluations:
          type: integer
          description: The equations of motion evaluated for the card, every run included.
    ToldRulesEcho:
      description: The rules echoed, defaults filled in.
      properties:
        takeoff_rules:
          allOf:
            - $ref: '#/components/schemas/TakeoffRulesEcho'
            - required: [screen_height_ft]
        landing_rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        landing_weight_lb:
          type: number
        go_to_screen:
          type: boolean
      required: [takeoff_rules, go_to_screen]
    ToldResponse:
      type: object
      allOf:
        - $ref: '#/components/schemas/ToldRulesEcho'
      required: [aircraft_id, accuracy, conditions, card]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/ConditionsEcho'
        card:
          $ref: '#/components/schemas/ToldCard'
      unevaluatedProperties: false
    ToldWeightLimit:
      type: object
      description: The heaviest weight whose card has a decision speed, and the bracket that found it.
      additionalProperties: false
      required: [status, weight_lb, binding_constraint, binding_limits, lower_bound, upper_bound, next_weight_lb, next_critical_field_length_ft, solver_runs]
      properties:
        status:
          $ref: '#/components/schemas/WeightLimitStatus'
        weight_lb:
          $ref: '#/components/schemas/TakeoffWeightLimit/properties/weight_lb'
        binding_constraint:
          $ref: '#/components/schemas/BindingConstraint'
        binding_limits:
          $ref: '#/components/schemas/BindingLimits'
        binding_status:
          type: string
          description: 'Only with `"binding_constraint":"solver_status"`: the status of the heavier card''s takeoff.'
        lower_bound:
          type: [string, 'null']
          description: With `decision_speed`, what sets S1's lower bound at `weight_lb`.
          enum: [vmcg, minimum_go_speed, null]
        upper_bound:
          type: [string, 'null']
          description: With `decision_speed`, what sets S1's upper bound at `weight_lb`.
          enum: [refusal_speed, rotation_speed, brake_energy_speed, null]
        next_weight_lb:
          $ref: '#/components/schemas/TakeoffWeightLimit/properties/next_weight_lb'
        next_critical_field_length_ft:
          type: [number, 'null']
          description: The critical field length at `next_weight_lb` (ft).
        solver_runs:
          type: integer
          description: The cards the search computed.
          minimum: 0
    ToldWeightLimitResponse:
      type: object
      allOf:
        - $ref: '#/components/schemas/ToldRulesEcho'
      required: [aircraft_id, accuracy, conditions, min_weight_lb, max_weight_lb, weight_tolerance_lb, weight_limit]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/SiteConditionsEcho'
        min_weight_lb: {type: number}
        max_weight_lb: {type: number}
        weight_tolerance_lb: {type: number}
        min_climb_rate_fpm:
          type: number
          description: As given; absent when not.
        weight_limit:
          $ref: '#/components/schemas/ToldWeightLimit'
        card:
          $ref: '#/components/schemas/ToldCard'
          description: The card at `weight_limit.weight_lb`; absent without a weight.
      unevaluatedProperties: false
    BrakesAndTires:
      type: object
      description: The wheels' ratings the TOLD card checks (docs/method.md, "TOLD"). The energy limit and the braked wheels go together (the brake-energy speed); the tire limit alone gives the tire speed check.
      additionalProperties: false
      properties:
        brake_energy_limit_ft_lb:
          type: [number, 'null']
          description: The energy one brake may absorb in a stop (ft-lb), 10,000 to 1,000,000,000.
          minimum: 10000
          maximum: 1000000000
        braked_wheels:
          type: [number, 'null']
          description: The brakes sharing the stop's energy, a whole number 1 to 64.
          minimum: 1
          maximum: 64
          multipleOf: 1
        tire_speed_limit_kt:
          type: [number, 'null']
          description: The tires' rated ground speed (kt), 50 to 400.
          minimum: 50
          maximum: 400
      dependentRequired:
        brake_energy_limit_ft_lb: [braked_wheels]
        braked_wheels: [brake_energy_limit_ft_lb]
    WeightLimitStatus:
      type: string
      description: |
        `found`: the limit lies inside the range (`binding_constraint` says what
        limits it). `max_weight_fits`: the whole range fits (`max_weight` binds).
        `none_fits`: not even `min_weight_lb` fits (`binding_constraint` says why;
        `weight_lb` is null). `deadline_exceeded`: the compute deadline ended the
        search; `weight_lb` is the heaviest weight known to fit so far (null when
        none was), and the answer is not cached.
      enum: [found, max_weight_fits, none_fits, deadline_exceeded]
    BindingConstraint:
      type: string
      description: |
        What stops a heavier weight: `field_length` (the distance reaches the
        distance available given), `climb_rate` (the engine-out climb rate at liftoff
        falls below `min_climb_rate_fpm`), `max_weight` (the top of the range), or
        `solver_status` (the heavier weight has no valid solution: the status that
        stopped it is `binding_status`). On the runway's declared distances:
        `takeoff_run_available` (TORA: the takeoff run under far-25, the balanced
        field length under milstol-1973), `takeoff_distance_available` (TODA,
        far-25), `accelerate_stop_distance_available` (ASDA, far-25),
        `climb_gradient` (the second-segment gradient, or no engine-out climb to
        the screen, far-25), `landing_distance_available` (LDA: the required
        landing distance under far-25, the landing distance under milstol-1973);
        `crosswind` (the reported crosswind is beyond the aircraft's
        `max_crosswind_kt`: no weight fits). The TOLD weight limit:
        `decision_speed` (S1's bounds meet: max(VMCG, minimum go speed) reaches
        min(refusal speed, VR, brake-energy speed)).
      enum: [field_length, climb_rate, max_weight, solver_status, takeoff_run_available, takeoff_distance_available, accelerate_stop_distance_available, climb_gradient, landing_distance_available, crosswind, decision_speed]
    BindingLimits:
      type: array
      description: Every limit that binds at `weight_lb`, `binding_constraint` first, then each other declared distance within 1 ft of its available one (a balanced V1 binds TODA and ASDA together).
      items:
        $ref: '#/components/schemas/BindingConstraint'
    TakeoffWeightLimit:
      type: object
      description: The field-length-limited takeoff weight and the bracket that found it.
      additionalProperties: false
      required:
        - status
        - weight_lb
        - binding_constraint
        - binding_limits
        - runway_length_available_ft
        - balanced_field_length_ft
        - margin_ft
        - next_weight_lb
        - next_balanced_field_length_ft
        - distance_jumps
        - solver_runs
      properties:
        status:
          $ref: '#/components/schemas/WeightLimitStatus'
        weight_lb:
          type: [number, 'null']
          description: The heaviest weight that fits (lb); null when none does (`none_fits`, or a deadline before any fitted).
        binding_constraint:
          $ref: '#/components/schemas/BindingConstraint'
        binding_status:
          type: string
          description: 'Only with `"binding_constraint":"solver_status"`: the status of the heavier run (a TakeoffResult `status`, such as `liftoff_speed_not_found`).'
        binding_limits:
          $ref: '#/components/schemas/BindingLimits'
        runway_length_available_ft:
          type: [number, 'null']
          description: 'The distance the balanced field length is held against (ft): `runway_length_available_ft` as given or, on declared distances under milstol-1973, TORA; null under far-25 on declared distances, where several bind (the result''s `far25.declared_distance_checks` has each).'
        balanced_field_length_ft:
          type: [number, 'null']
          description: The balanced field length at `weight_lb` (ft); null without a weight.
        margin_ft:
          type: [number, 'null']
          description: '`runway_length_available_ft` minus `balanced_field_length_ft` (ft), >= 0; null without a weight or without `runway_length_available_ft`.'
        next_weight_lb:
          type: [number, 'null']
          description: The lightest weight known not to fit (lb), the bracket's other end; null when every weight of the range fits.
        next_balanced_field_length_ft:
          type: [number, 'null']
          description: The balanced field length at `next_weight_lb` (ft); null when that run had no solution.
        distance_jumps:
          type: boolean
          description: The field length jumps by more than 5 ft between the two ends of the final bracket (a 1% raise of the liftoff speed, or a change of balancing iteration count), so no weight puts the field within a foot of the runway.
        solver_runs:
          type: integer
          description: The takeoffs the search solved.
          minimum: 0
    LandingWeightLimit:
      type: object
      description: The field-length-limited landing weight and the bracket that found it.
      additionalProperties: false
      required:
        - status
        - weight_lb
        - binding_constraint
        - binding_limits
        - landing_distance_available_ft
        - total_distance_ft
        - margin_ft
        - next_weight_lb
        - next_total_distance_ft
        - distance_jumps
        - solver_runs
      properties:
        status:
          $ref: '#/components/schemas/WeightLimitStatus'
        weight_lb:
          $ref: '#/components/schemas/TakeoffWeightLimit/properties/weight_lb'
        binding_constraint:
          $ref: '#/components/schemas/BindingConstraint'
        binding_status:
          type: string
          description: 'Only with `"binding_constraint":"solver_status"`: the status of the heavier run (a LandingResult `status`, such as `nosewheel_first`).'
        binding_limits:
          $ref: '#/components/schemas/BindingLimits'
        landing_distance_available_ft:
          type: [number, 'null']
          description: 'The distance the total landing distance is held against (ft): `landing_distance_available_ft` as given or, on declared distances under milstol-1973, LDA; null under far-25 on declared distances (the result''s `far25` has the required distance against LDA).'
        total_distance_ft:
          type: [number, 'null']
          description: The total landing distance at `weight_lb` (ft); null without a weight.
        margin_ft:
          type: [number, 'null']
          description: '`landing_distance_available_ft` minus `total_distance_ft` (ft), >= 0; null without a weight or without `landing_distance_available_ft`.'
        next_weight_lb:
          $ref: '#/components/schemas/TakeoffWeightLimit/properties/next_weight_lb'
        next_total_distance_ft:
          type: [number, 'null']
          description: The total landing distance at `next_weight_lb` (ft); null when that run had no solution.
        distance_jumps:
          type: boolean
          description: The landing distance jumps by more than 5 ft between the two ends of the final bracket (a 1% raise of the approach speed), so no weight lands within a foot of the distance available.
        solver_runs:
          type: integer
          description: The landings the search solved.
          minimum: 0
    TakeoffWeightLimitResponse:
      type: object
      additionalProperties: false
      required:
        - aircraft_id
        - accuracy
        - conditions
        - rules
        - min_weight_lb
        - max_weight_lb
        - weight_tolerance_lb
        - weight_limit
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/SiteConditionsEcho'
        rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
        runway_length_available_ft:
          type: number
          description: As given; absent on the runway's declared distances.
        min_weight_lb:
          type: number
        max_weight_lb:
          type: number
        weight_tolerance_lb:
          type: number
        min_climb_rate_fpm:
          type: number
          description: As given; absent when not.
        weight_limit:
          $ref: '#/components/schemas/TakeoffWeightLimit'
        result:
          $ref: '#/components/schemas/TakeoffResult'
          description: The takeoff at `weight_limit.weight_lb` (with its history when `options` asked); absent when there is no weight.
    LandingWeightLimitResponse:
      type: object
      additionalProperties: false
      required:
        - aircraft_id
        - accuracy
        - conditions
        - rules
        - min_weight_lb
        - max_weight_lb
        - weight_tolerance_lb
        - weight_limit
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/SiteConditionsEcho'
        rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        landing_distance_available_ft:
          type: number
          description: As given; absent on the runway's declared distances.
        min_weight_lb:
          type: number
        max_weight_lb:
          type: number
        weight_tolerance_lb:
          type: number
        weight_limit:
          $ref: '#/components/schemas/LandingWeightLimit'
        result:
          $ref: '#/components/schemas/LandingResult'
          description: The landing at `weight_limit.weight_lb` (with its history when `options` asked); absent when there is no weight.
    SensitivityStepsEcho:
      description: The steps used, every field present.
      allOf:
        - $ref: '#/components/schemas/SensitivitySteps'
        - required: [weight_lb, runway_altitude_ft, temperature_F, headwind_kt, runway_slope_percent, wind_speed_kt]
    SensitivityFigure:
      type: object
      description: How a sensitivity was differenced and whether it holds, beside its slope and step.
      required: [scheme, valid, spans_jump, jump_ft, note]
      properties:
        scheme:
          type: string
          description: |
            `central`: (f(x+h) - f(x-h)) / 2h. `forward`: looking up from x; second
            order, (-3f(x) + 4f(x+h) - f(x+2h)) / 2h, from a zero headwind or at the
            bottom of the valid range (looking down, with a negative step, at its top);
            first order, (f(x+h) - f(x)) / h, when a discrete change lies between x-h
            and x. `backward`: first order, (f(x) - f(x-h)) / h, when a discrete change
            lies between x and x+h. `comparison` (the surface only): not a derivative,
            the difference between the run on the reported surface and on the same
            runway dry.
          enum: [central, forward, backward, comparison]
        valid:
          type: boolean
          description: Every run the difference needed gave a solution, and at most one side of a central difference spans a discrete change.
        spans_jump:
          type: boolean
          description: The runs within the step differ in a discrete choice (a liftoff or approach speed raise, what sets the liftoff speed, the balance status, a glide slope reset); `note` says which.
        jump_ft:
          type: number
          description: 'The distance''s change across the discrete change located, in the direction of increasing variable, beyond what the slope accounts for (ft): f(x+h) - (f(x) + slope h) for one above x, f(x) - (f(x-h) + slope h) for one below; 0 when none was located.'
        note:
          type: string
          description: Why the figure is not valid, or what jump it spans (empty when neither).
    WeightSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_1000_lb, step_lb]
      properties:
        ft_per_1000_lb:
          type: [number, 'null']
          description: The distance's change per 1000 lb of weight (ft); null when not valid.
        step_lb:
          type: number
          description: The step (lb); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    AltitudeSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_1000_ft, step_ft]
      properties:
        ft_per_1000_ft:
          type: [number, 'null']
          description: The distance's change per 1000 ft of runway altitude (ft); null when not valid.
        step_ft:
          type: number
          description: The step (ft); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    TemperatureSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_deg_F, step_deg_F]
      properties:
        ft_per_deg_F:
          type: [number, 'null']
          description: The distance's change per °F about the day's temperature at the runway altitude (ft); null when not valid.
        step_deg_F:
          type: number
          description: The step (°F); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    HeadwindSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_kt, step_kt]
      properties:
        ft_per_kt:
          type: [number, 'null']
          description: The distance's change per knot of headwind (ft; negative when a headwind shortens it); null when not valid.
        step_kt:
          type: number
          description: The step (kt); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    SlopeSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_percent, step_percent]
      properties:
        ft_per_percent:
          type: [number, 'null']
          description: The distance's change per percent of runway slope, uphill positive (ft); null when not valid.
        step_percent:
          type: number
          description: The step (%); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    WindSpeedSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_per_kt, step_kt]
      properties:
        ft_per_kt:
          type: [number, 'null']
          description: The distance's change per knot of the reported wind's speed, its direction held (ft); null when not valid.
        step_kt:
          type: number
          description: The step (kt); negative when the one-sided difference looks down.
      unevaluatedProperties: false
    SurfaceSensitivity:
      type: object
      allOf:
        - $ref: '#/components/schemas/SensitivityFigure'
      required: [ft_against_dry]
      properties:
        ft_against_dry:
          type: [number, 'null']
          description: The distance on the reported surface minus on the same runway dry (ft); null when either run had no solution.
      unevaluatedProperties: false
    Sensitivities:
      type: object
      additionalProperties: false
      description: The 1973 four, `headwind` replaced by `wind_speed` with a reported wind; `runway_slope` with a runway, `surface` with its surface report.
      required: [weight, runway_altitude, temperature]
      properties:
        runway_slope:
          $ref: '#/components/schemas/SlopeSensitivity'
        wind_speed:
          $ref: '#/components/schemas/WindSpeedSensitivity'
        surface:
          $ref: '#/components/schemas/SurfaceSensitivity'
        weight:
          $ref: '#/components/schemas/WeightSensitivity'
        runway_altitude:
          $ref: '#/components/schemas/AltitudeSensitivity'
        temperature:
          $ref: '#/components/schemas/TemperatureSensitivity'
        headwind:
          $ref: '#/components/schemas/HeadwindSensitivity'
    TakeoffSensitivitiesResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, conditions, rules, steps, base, sensitivities, solver_runs]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/ConditionsEcho'
        rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
        steps:
          $ref: '#/components/schemas/SensitivityStepsEcho'
        base:
          type: object
          description: The run at the conditions given.
          additionalProperties: false
          required: [balanced_field_length_ft, status, valid]
          properties:
            balanced_field_length_ft:
              type: [number, 'null']
              description: Its balanced field length (ft); null when it did not balance.
            status:
              $ref: '#/components/schemas/TakeoffResult/properties/status'
            valid:
              type: boolean
              description: It balanced (`balanced` or `balanced_at_vmcg`).
        sensitivities:
          $ref: '#/components/schemas/Sensitivities'
        solver_runs:
          type: integer
          description: The takeoffs solved, the base run included.
          minimum: 1
    LandingSensitivitiesResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, conditions, rules, steps, base, sensitivities, solver_runs]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        conditions:
          $ref: '#/components/schemas/ConditionsEcho'
        rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        steps:
          $ref: '#/components/schemas/SensitivityStepsEcho'
        base:
          type: object
          description: The run at the conditions given.
          additionalProperties: false
          required: [total_distance_ft, status, valid]
          properties:
            total_distance_ft:
              type: [number, 'null']
              description: Its total landing distance (ft); null when it did not end `ok`.
            status:
              $ref: '#/components/schemas/LandingResult/properties/status'
            valid:
              type: boolean
              description: It ended `ok`.
        sensitivities:
          $ref: '#/components/schemas/Sensitivities'
        solver_runs:
          type: integer
          description: The landings solved, the base run included.
          minimum: 1
    ChartTakeoff:
      type: object
      description: The takeoff at a chart point (as `POST /v1/takeoff` gives these figures).
      additionalProperties: false
      required: [status, balanced_field_length_ft, v1_kt, vr_kt, vlof_kt, continued_distance_ft, aborted_distance_ft]
      properties:
        status:
          $ref: '#/components/schemas/TakeoffResult/properties/status'
        balanced_field_length_ft:
          $ref: '#/components/schemas/TakeoffResult/properties/balanced_field_length_ft'
        v1_kt:
          $ref: '#/components/schemas/TakeoffResult/properties/v1_kt'
        vr_kt:
          $ref: '#/components/schemas/TakeoffResult/properties/vr_kt'
        vlof_kt:
          $ref: '#/components/schemas/TakeoffResult/properties/vlof_kt'
        continued_distance_ft:
          $ref: '#/components/schemas/TakeoffResult/properties/continued_distance_ft'
        aborted_distance_ft:
          $ref: '#/components/schemas/TakeoffResult/properties/aborted_distance_ft'
    ChartLanding:
      type: object
      description: The landing at a chart point (as `POST /v1/landing` gives these figures).
      additionalProperties: false
      required: [status, total_distance_ft, approach_speed_kt, air_distance_ft, ground_distance_ft]
      properties:
        status:
          $ref: '#/components/schemas/LandingResult/properties/status'
        total_distance_ft:
          $ref: '#/components/schemas/LandingResult/properties/total_distance_ft'
        approach_speed_kt:
          $ref: '#/components/schemas/LandingResult/properties/approach_speed_kt'
        air_distance_ft:
          $ref: '#/components/schemas/LandingResult/properties/air_distance_ft'
        ground_distance_ft:
          $ref: '#/components/schemas/LandingResult/properties/ground_distance_ft'
    ChartPoint:
      type: object
      additionalProperties: false
      required: [weight_lb]
      properties:
        weight_lb:
          type: number
          description: WT (lb).
        takeoff:
          $ref: '#/components/schemas/ChartTakeoff'
          description: With `takeoff_rules`.
        landing:
          $ref: '#/components/schemas/ChartLanding'
          description: With `landing_rules`.
    ChartCurve:
      type: object
      description: One runway altitude and atmosphere.
      additionalProperties: false
      required: [runway_altitude_ft, atmosphere, points]
      properties:
        runway_altitude_ft:
          type: number
          description: HF (ft).
        atmosphere:
          $ref: '#/components/schemas/AtmosphereEcho'
        points:
          type: array
          description: One per weight, in the request's order.
          items:
            $ref: '#/components/schemas/ChartPoint'
        takeoff_weight_limit:
          $ref: '#/components/schemas/TakeoffWeightLimit'
          description: With `runway_length_available_ft`.
        landing_weight_limit:
          $ref: '#/components/schemas/LandingWeightLimit'
          description: With `landing_distance_available_ft`.
    ChartsResponse:
      type: object
      additionalProperties: false
      required: [aircraft_id, accuracy, headwind_kt, curves]
      properties:
        aircraft_id:
          $ref: '#/components/schemas/AircraftIdEcho'
        accuracy:
          $ref: '#/components/schemas/AccuracyEcho'
        headwind_kt:
          type: number
          description: VWK (kt).
        takeoff_rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
        landing_rules:
          $ref: '#/components/schemas/LandingRulesEcho'
        runway_length_available_ft:
          type: number
          description: As given; absent on the runway's declared distances.
        landing_distance_available_ft:
          type: number
          description: As given; absent on the runway's declared distances.
        min_weight_lb:
          type: number
        max_weight_lb:
          type: number
        runway:
          $ref: '#/components/schemas/Conditions/properties/runway'
        wind:
          $ref: '#/components/schemas/Conditions/properties/wind'
        curves:
          type: array
          description: Runway altitude outer, atmosphere inner.
          items:
            $ref: '#/components/schemas/ChartCurve'
    DeckRun:
      description: One EXSEQ 5 (takeoff) or 6 (landing) of the deck, over its altitudes (outer) by weights (inner).
      oneOf:
        - $ref: '#/components/schemas/TakeoffDeckRun'
        - $ref: '#/components/schemas/LandingDeckRun'
      discriminator:
        propertyName: kind
        mapping:
          takeoff: '#/components/schemas/TakeoffDeckRun'
          landing: '#/components/schemas/LandingDeckRun'
    DeckRunFields:
      type: object
      description: What every run of a deck has.
      required: [line, aircraft_id, cases]
      properties:
        line:
          type: integer
          description: The deck line of the namelist MAIN that started the case.
          minimum: 1
        aircraft_id:
          type: string
          description: The content hash of the aircraft the deck defined for this run; stored, so usable afterwards.
          pattern: '^[0-9a-f]{32}$'
        cases:
          type: array
          description: Runway altitudes (outer) by weights (inner); each case has the result its run's `kind` names.
          items:
            $ref: '#/components/schemas/MatrixCase'
    TakeoffDeckRun:
      type: object
      description: An EXSEQ 5, a takeoff for every case.
      allOf:
        - $ref: '#/components/schemas/DeckRunFields'
      required: [kind, takeoff_rules]
      properties:
        kind:
          type: string
          const: takeoff
        takeoff_rules:
          $ref: '#/components/schemas/TakeoffRulesEcho'
      unevaluatedProperties: false
    LandingDeckRun:
      type: object
      description: An EXSEQ 6, a landing for every case.
      allOf:
        - $ref: '#/components/schemas/DeckRunFields'
      required: [kind, landing_rules]
      properties:
        kind:
          type: string
          const: landing
        landing_rules:
          $ref: '#/components/schemas/LandingRulesEcho'
      unevaluatedProperties: false
    DeckResponse:
      type: object
      additionalProperties: false
      required: [engine_id, titles, runs]
      properties:
        engine_id:
          type: string
          description: Title card 1, columns 2-20 (from the last title cards read).
        titles:
          type: array
          description: Title card 1 columns 21-80, and title card 2.
          items:
            type: string
          minItems: 2
          maxItems: 2
        runs:
          type: array
          maxItems: 100
          items:
            $ref: '#/components/schemas/DeckRun'
