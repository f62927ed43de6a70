openapi: 3.1.0
info:
  title: aeroresp
  version: 0.2.0
  summary: Flexible launch-vehicle responses to winds and gusts, gust sweeps and flutter.
  description: |
    Jobs (docs/design.md §3) are submitted as JSON documents `{"kind": ...}`, validated against
    the JSON Schemas bundled below under components/schemas (the same schemas are served one
    by one under /v1/schemas/), queued in SQLite and run by a worker pool. This file is
    self-contained: clients can be generated from it alone. Its schema part and info.version
    are written by scripts/bundle-openapi from schemas/*.json and CMakeLists.txt.
    The same documents run offline with `aeroresp run JOB.json`.

    Every error is `application/problem+json` (RFC 9457): `type` is
    `https://aeroresp.dev/problems/<slug>`, and `pointer` the JSON pointer of the offending
    field where there is one. Each response below names the slugs it can carry. When the
    server runs with a token, every route but /v1/health, /v1/openapi.json, /v1/openapi.yaml,
    / and /dashboard/* needs `Authorization: Bearer <token>` (401 `unauthorized`).

    Any route refuses a request before reading its body with 400 (`invalid-utf8`,
    `bad-request` for a malformed Content-Length), 411 `length-required` (a chunked body),
    413 `payload-too-large` (Content-Length beyond --max-body-mb), 415
    `unsupported-content-encoding` (a compressed body) or 501 `not-implemented` (a method
    other than GET, HEAD, POST, DELETE, OPTIONS); an unknown path is 404 `not-found`.
  license:
    name: GPL-3.0-or-later
    identifier: GPL-3.0-or-later
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []
  - {}
paths:
  /v1/jobs:
    post:
      summary: Submit a job
      operationId: submitJob
      parameters:
        - name: wait
          in: query
          description: 'Hold the reply up to this many seconds (0..60) until the job ends; a long poll that sleeps, no busy wait. At most --max-waits long polls (a quarter of --http-threads, 16) wait at once; beyond, the reply comes at once with the job as it is, as wait=0 would.'
          schema: {type: number, minimum: 0, maximum: 60}
        - name: Idempotency-Key
          in: header
          description: 'The same key with the same body returns the first job (200); with another body 409.'
          schema: {type: string, minLength: 1, maxLength: 255}
      requestBody:
        required: true
        description: 'A job; its kind selects the schema /v1/schemas/{kind}.job.schema.json. Sent as `Content-Type: application/json` (parameters such as charset=utf-8 allowed; anything else is 415). Needs Content-Length (no chunked bodies), at most 8 MiB, its headers within --header-deadline-s (10 s) and its body within --body-deadline-s (60 s) after them. A key repeated in any object is 400 `duplicate-key` with the pointer of the repeat. A wind_ensemble that splits into more shard jobs than --max-queue holds is 422 `job-too-large` (it could never be queued). Every range check of the kind runs before the job is queued (422 invalid-value with the field''s pointer), and its estimated work, result size and peak memory are checked against the server''s --max-job-cost, --max-result-mb and --job-memory-mb (422 job-too-large naming the field that makes the job large).'
        content:
          application/json:
            schema: {$ref: '#/components/schemas/Job'}
      responses:
        '200':
          description: 'The job ended within the wait, or an idempotent replay.'
          headers: {Location: {$ref: '#/components/headers/Location'}}
          content: {application/json: {schema: {$ref: '#/components/schemas/JobStatus'}}}
        '202':
          description: 'Queued or running.'
          headers: {Location: {$ref: '#/components/headers/Location'}}
          content: {application/json: {schema: {$ref: '#/components/schemas/JobStatus'}}}
        '400':
          description: '`malformed-json` (the body is not JSON), `duplicate-key` (a key repeated in an object; pointer: the repeat), `invalid-utf8`, `bad-request` (the wait parameter or the Idempotency-Key header).'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-vehicle`, `unknown-wind`, `unknown-surface`: the job names a catalog entry the catalog does not hold (pointer: the field).'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '409':
          description: '`idempotency-conflict`: the Idempotency-Key was used for a different job.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '411':
          description: '`length-required`: no Content-Length, or a chunked body.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '413':
          description: '`payload-too-large`: the body is larger than --max-body-mb.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '415':
          description: '`unsupported-media-type` (a Content-Type other than application/json), `unsupported-content-encoding` (a compressed body).'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '422':
          description: '`schema-violation` (the kind''s schema), `unknown-kind`, `invalid-value` (a range check of the kind), `unknown-band` (a flight time outside every band of the vehicle), `job-too-large` (--max-job-cost, --max-result-mb, or an ensemble of more shards than --max-queue); pointer: the field.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '429': {$ref: '#/components/responses/QueueFull'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
        '507': {$ref: '#/components/responses/StorageFull'}
    get:
      summary: List jobs, newest first (without results)
      description: The jobs users submitted; the shard jobs of a split ensemble are listed under their parent (`?parent=ID`), which reads as one job. Page on with `before` set to the last id of a page.
      operationId: listJobs
      parameters:
        - {name: status, in: query, description: 'The status the job object shows (a parent whose shards have started is running).', schema: {$ref: '#/components/schemas/Status'}}
        - {name: kind, in: query, schema: {$ref: '#/components/schemas/Kind'}}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}}
        - {name: parent, in: query, description: 'List the shard jobs of this job instead of the top-level jobs (404 for an unknown id).', schema: {type: string}}
        - {name: before, in: query, description: 'Only jobs submitted before this one: the next page after a page that ended with it (404 for an unknown id).', schema: {type: string}}
      responses:
        '200':
          description: Jobs
          content:
            application/json:
              schema: {type: object, required: [jobs], properties: {jobs: {type: array, items: {$ref: '#/components/schemas/JobStatus'}}}}
        '400': {$ref: '#/components/responses/BadQuery'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-job`: the `parent` or `before` query parameter names no job.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/jobs/{id}:
    parameters: [{$ref: '#/components/parameters/JobId'}]
    get:
      summary: A job's status and progress
      operationId: getJob
      responses:
        '200':
          description: 'The job'
          content: {application/json: {schema: {$ref: '#/components/schemas/JobStatus'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/UnknownJob'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
    delete:
      summary: Cancel a job
      description: 'A queued job is cancelled at once; a running one at its next progress step (its status stays running until then); a finished job is left as it is.'
      operationId: cancelJob
      responses:
        '200':
          description: 'The job after the request'
          content: {application/json: {schema: {$ref: '#/components/schemas/JobStatus'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/UnknownJob'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/jobs/{id}/result:
    parameters: [{$ref: '#/components/parameters/JobId'}]
    get:
      summary: A finished job's result
      description: 'The result validates against /v1/schemas/{kind}.result.schema.json and carries "cache" {hits, misses}. A failed job answers with its problem and that problem''s status code (422 or 500 below). With `Accept: text/csv` preferred over application/json, the CSV of one table as /v1/jobs/{id}/result.csv gives it (the query parameter table selects it there too). Stored results carry a checksum checked on every read; a damaged one answers 500 `result-corrupt` (JSON, CSV and plots alike), never a 200.'
      operationId: getResult
      responses:
        '200':
          description: 'The result'
          content:
            application/json: {schema: {$ref: '#/components/schemas/Result'}}
            text/csv: {schema: {type: string}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-job`; with Accept text/csv, `unknown-table`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '406': {$ref: '#/components/responses/NoTable'}
        '409':
          description: '`job-not-finished` (queued or running), `job-cancelled`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '422':
          description: 'The job failed: its problem, e.g. `invalid-value` found while it ran, or `job-limit-exceeded` (with "limit": memory, cpu or wall) when it went beyond --job-memory-mb, --job-cpu-s or --job-wall-s.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '500':
          description: 'The job failed as `worker-crashed` (it killed its worker --max-attempts times; "signal" and "attempts" say how), `result-corrupt` (the stored result does not match its checksum), or `internal`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/jobs/{id}/result.csv:
    parameters: [{$ref: '#/components/parameters/JobId'}]
    get:
      summary: One table of a finished job's result as CSV
      description: 'Without `table`, the result''s first table; GET /v1/jobs/{id}/plots lists every table with its href.'
      operationId: getResultCsv
      parameters:
        - name: table
          in: query
          description: 'The table to export; absent: the first one. An unknown name is 404 `unknown-table`, whose detail lists the tables.'
          schema: {type: string}
      responses:
        '200':
          description: 'RFC 4180 CSV with a header row naming columns and units. A text cell that begins with =, +, -, @, a tab or a carriage return is written as "''<text>" so that no spreadsheet runs it as a formula (OWASP CSV injection); numbers, negative ones included, stay numbers.'
          content: {text/csv: {schema: {type: string}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-job`, `unknown-table`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '406': {$ref: '#/components/responses/NoTable'}
        '409': {$ref: '#/components/responses/NotSucceeded'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/jobs/{id}/events:
    parameters: [{$ref: '#/components/parameters/JobId'}]
    get:
      summary: Server-sent events of a job's status and progress
      description: |
        text/event-stream. An `event: status` whose `data` is the job's JobStatus as JSON whenever
        its status or progress changes, a final `event: end` (data: the finished JobStatus) when it
        is finished, then the stream closes; a `: keep-alive` comment every 15 s. Decoded, the
        stream is a sequence of JobEvent. At most --max-streams streams are open at once (503
        with Retry-After beyond), each closes after 10 minutes.
      operationId: jobEvents
      responses:
        '200':
          description: 'The stream: events whose data is a JobStatus'
          content:
            text/event-stream:
              schema:
                type: string
                contentMediaType: text/event-stream
                contentSchema: {type: array, items: {$ref: '#/components/schemas/JobEvent'}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/UnknownJob'}
        '500': {$ref: '#/components/responses/Internal'}
        '503':
          description: '`too-many-streams` (see Retry-After), or the store is unavailable (`store-unavailable`, `store-busy`).'
          headers: {Retry-After: {$ref: '#/components/headers/Retry-After'}}
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /v1/jobs/{id}/plots:
    parameters: [{$ref: '#/components/parameters/JobId'}]
    get:
      summary: The SVG plots and CSV tables of a finished job
      operationId: listPlots
      responses:
        '200':
          description: 'Plot names, titles, kinds and hrefs (each href answers image/svg+xml), and the CSV tables with theirs'
          content:
            application/json:
              schema:
                type: object
                required: [job, kind, plots, tables]
                properties:
                  job: {type: string}
                  kind: {$ref: '#/components/schemas/Kind'}
                  plots:
                    type: array
                    items:
                      type: object
                      required: [name, title, kind, href]
                      properties: {name: {type: string}, title: {type: string}, kind: {type: string}, href: {type: string}}
                  tables:
                    type: array
                    items:
                      type: object
                      required: [name, href]
                      properties: {name: {type: string}, href: {type: string}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/UnknownJob'}
        '409': {$ref: '#/components/responses/NotSucceeded'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/jobs/{id}/plots/{name}.svg:
    parameters:
      - {$ref: '#/components/parameters/JobId'}
      - {name: name, in: path, required: true, description: "A figure's name as /plots lists it (use its href). A name may hold a load indicator's '@' and '+' (wind_70s_bending_moment@sic_sii_interstage, lateral_acceleration@1e+1); the path is percent-decoded, so '@' may be sent raw or as %40.", schema: {type: string}}
    get:
      summary: One plot, drawn by the server
      operationId: getPlot
      responses:
        '200':
          description: 'The plot'
          content: {image/svg+xml: {schema: {type: string}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-job`, `unknown-plot`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '409': {$ref: '#/components/responses/NotSucceeded'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/vehicles:
    get:
      summary: The catalog's vehicles
      description: "`vehicles` lists the names; `entries` gives each one's one-line description and key figures: length_m, bands, flight_times_s, bending_modes, slosh_modes and stations (the station names that bending_moment@S and the other station load indicators take). GET /v1/vehicles/{name} gives the whole document."
      operationId: listVehicles
      responses:
        '200':
          description: 'Names and entries'
          content: {application/json: {schema: {$ref: '#/components/schemas/CatalogListingVehicles'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /v1/vehicles/{name}:
    parameters: [{name: name, in: path, required: true, schema: {type: string}}]
    get:
      summary: A catalog vehicle's document (the same fields an inline vehicle takes)
      operationId: getVehicle
      responses:
        '200':
          description: 'The vehicle'
          content: {application/json: {schema: {$ref: '#/components/schemas/Definitions_vehicle'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-vehicle`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /v1/winds:
    get:
      summary: The catalog's wind profiles
      description: "`winds` lists the names; `entries` gives each one's one-line description and key figures: the profile model's component, from_m, to_m, step_m, peak_mps, peak_altitude_m and rms_mps. GET /v1/winds/{name} gives the whole document."
      operationId: listWinds
      responses:
        '200':
          description: 'Names and entries'
          content: {application/json: {schema: {$ref: '#/components/schemas/CatalogListingWinds'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /v1/winds/{name}:
    parameters: [{name: name, in: path, required: true, schema: {type: string}}]
    get:
      summary: A catalog wind's document
      operationId: getWind
      responses:
        '200':
          description: 'The wind'
          content: {application/json: {schema: {type: object, additionalProperties: true}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-wind`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /v1/surfaces:
    get:
      summary: The catalog's lifting surfaces (flutter models)
      description: "`surfaces` lists the names; `entries` gives each one's one-line description and key figures: semispan_m, root_chord_m, tip_chord_m, sweep_deg, pitch_frequency_hz and measured_flutter (the MIT/WADC report's measured point: mach, speed_mps, frequency_hz; null for a model that did not flutter). GET /v1/surfaces/{name} gives the whole document."
      operationId: listSurfaces
      responses:
        '200':
          description: 'Names and entries'
          content: {application/json: {schema: {$ref: '#/components/schemas/CatalogListingSurfaces'}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
  /v1/surfaces/{name}:
    parameters: [{name: name, in: path, required: true, schema: {type: string}}]
    get:
      summary: A catalog surface's document with its measured flutter points
      operationId: getSurface
      responses:
        '200':
          description: 'The surface'
          content: {application/json: {schema: {type: object, additionalProperties: true}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-surface`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /v1/schemas/{name}:
    parameters: [{name: name, in: path, required: true, description: 'e.g. wind_response.job.schema.json, wind_response.result.schema.json', schema: {type: string}}]
    get:
      summary: A JSON Schema (draft-07) of a job kind's request or result, or a shared one
      operationId: getSchema
      responses:
        '200':
          description: 'The schema'
          content: {application/schema+json: {schema: {type: object, additionalProperties: true}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`unknown-schema`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /v1/cache:
    get:
      summary: The impulse-response / growth-function cache
      operationId: getCache
      parameters:
        - name: limit
          in: query
          description: 'Most recently used entries listed (0..1000; beyond is 400 `bad-request`)'
          schema: {type: integer, minimum: 0, maximum: 1000, default: 100}
      responses:
        '200':
          description: 'Totals (hits and misses since start) and recent entries'
          content:
            application/json:
              schema:
                type: object
                required: [entries, bytes, limit_bytes, hits, misses]
                properties:
                  entries: {type: integer}
                  bytes: {type: integer}
                  limit_bytes: {type: integer}
                  hits: {type: integer}
                  misses: {type: integer}
                  stores: {type: integer}
                  evictions: {type: integer}
                  recent:
                    type: array
                    items:
                      type: object
                      properties:
                        key: {type: string}
                        kind: {type: string}
                        bytes: {type: integer}
                        hits: {type: integer}
                        created_at: {type: string}
                        last_used_ms: {type: integer}
        '400': {$ref: '#/components/responses/BadQuery'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NoCache'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
    delete:
      summary: Empty the cache
      operationId: clearCache
      responses:
        '200':
          description: 'How many entries were removed'
          content: {application/json: {schema: {type: object, required: [removed], properties: {removed: {type: integer}}}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NoCache'}
        '500': {$ref: '#/components/responses/Internal'}
        '503': {$ref: '#/components/responses/StoreUnavailable'}
  /v1/health:
    get:
      summary: Liveness, queue depth and the store (no token needed)
      description: 'Always 200 while the process serves. status is degraded, with each cause in reasons, while the job store (SQLite file or PostgreSQL) does not answer (store-unavailable; store.reachable false, queue_depth null), while the SQLite file or its WAL was deleted or replaced under the server (store-replaced; writes are refused until a restart), while results wait for disk space (storage-full), and while a worker process has sent no heartbeat (or used no CPU) for 3 s (worker-unresponsive, the slot in stuck_workers; it is killed at --worker-silence-s).'
      operationId: health
      security: []
      responses:
        '200':
          description: 'OK'
          content:
            application/json:
              schema:
                type: object
                required: [status, queue_depth, workers, node, store]
                properties:
                  status: {enum: [ok, degraded]}
                  queue_depth: {type: [integer, 'null']}
                  workers: {type: integer}
                  node: {type: string, description: 'this server''s node name (claims record it)'}
                  store:
                    type: object
                    required: [backend, reachable, detail]
                    properties:
                      backend: {enum: [sqlite, postgresql]}
                      reachable: {type: boolean}
                      detail: {type: string, description: 'the file, or host/port/database (no password)'}
                  reasons:
                    type: array
                    items:
                      type: object
                      required: [reason, detail]
                      properties:
                        reason: {enum: [store-unavailable, store-replaced, storage-full, worker-unresponsive]}
                        detail: {type: string}
                  stuck_workers:
                    type: array
                    items:
                      type: object
                      properties:
                        job: {type: string}
                        attempt: {type: integer}
                        silent_s: {type: number}
                        why: {enum: ['no heartbeat', 'no CPU time']}
        '400': {$ref: '#/components/responses/RequestRefused'}
  /metrics:
    get:
      summary: Prometheus text metrics
      description: 'Jobs by kind and status, queue depth, workers busy, job duration histogram by kind, cache hits/misses/entries/bytes, HTTP requests by route, method and status code, whether the store is reachable; every sample carries the label node (this server''s --node).'
      operationId: metrics
      responses:
        '200':
          description: 'Text exposition format 0.0.4'
          content: {text/plain: {schema: {type: string}}}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404':
          description: '`not-found`: metrics are not enabled on this server.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
        '500': {$ref: '#/components/responses/Internal'}
  /v1/openapi.json:
    get:
      summary: This document as JSON (no token needed)
      operationId: openapiJson
      security: []
      responses:
        '400': {$ref: '#/components/responses/RequestRefused'}
        '200':
          description: 'OpenAPI 3.1'
          content: {application/json: {schema: {type: object, additionalProperties: true}}}
        '500': {$ref: '#/components/responses/Internal'}
  /v1/openapi.yaml:
    get:
      summary: This document as YAML, its source (no token needed)
      operationId: openapiYaml
      security: []
      responses:
        '400': {$ref: '#/components/responses/RequestRefused'}
        '200':
          description: 'OpenAPI 3.1'
          content: {application/yaml: {schema: {type: string}}}
        '500': {$ref: '#/components/responses/Internal'}
  /:
    get:
      summary: The dashboard (static HTML; no token needed to load it)
      description: "Served, like every /dashboard/ file, with Content-Security-Policy (only this server's scripts, frame-ancestors 'none') and X-Frame-Options: DENY: no other site may frame it."
      operationId: dashboard
      security: []
      responses:
        '400': {$ref: '#/components/responses/RequestRefused'}
        '200':
          description: 'HTML'
          content: {text/html: {schema: {type: string}}}
  /dashboard/{file}:
    parameters: [{name: file, in: path, required: true, schema: {type: string}}]
    get:
      summary: The dashboard's static files and its list of example jobs (examples.json)
      operationId: dashboardFile
      security: []
      responses:
        '200': {description: 'The file'}
        '404':
          description: '`not-found`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
  /dashboard/vendor/uplot/{file}:
    parameters: [{name: file, in: path, required: true, schema: {type: string, enum: [uPlot.iife.min.js, uPlot.min.css, LICENSE]}}]
    get:
      summary: uPlot (MIT), the plotting library of the dashboard's interactive charts, vendored from npm and served by the server itself
      operationId: dashboardVendorFile
      security: []
      responses:
        '200': {description: 'The file (text/javascript, text/css or text/plain)'}
        '404':
          description: '`not-found`.'
          content: {application/problem+json: {schema: {$ref: '#/components/schemas/Problem'}}}
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer, description: 'Set with --token or AERORESP_TOKEN.'}
  parameters:
    JobId:
      name: id
      in: path
      required: true
      schema: {type: string, pattern: '^[A-Za-z0-9_.-]+$'}
  headers:
    Location:
      description: /v1/jobs/{id}
      schema: {type: string}
    Retry-After:
      description: 'Seconds to wait before retrying.'
      schema: {type: integer}
  responses:
    RequestRefused:
      description: '`invalid-utf8` (the path, query or a header is not UTF-8) or `bad-request` (a malformed Content-Length): refused before any route runs, as on every route.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Unauthorized:
      description: '`unauthorized`: the server runs with a token and the request has no `Authorization: Bearer <token>` that matches (WWW-Authenticate: Bearer).'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    UnknownJob:
      description: '`unknown-job`: no job has this id.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    NotSucceeded:
      description: '`job-not-finished`: the job has not succeeded (queued, running, failed or cancelled), so it has no plots or tables.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    NoTable:
      description: '`not-acceptable`: the result has no table to give as CSV.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    BadQuery:
      description: '`bad-request`: a query parameter is out of its range or not one of its values (detail names it).'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    NoCache:
      description: '`no-cache`: this server runs without a cache (--cache-mb 0).'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    QueueFull:
      description: '`queue-full`: the queue holds --max-queue jobs; retry after Retry-After seconds.'
      headers: {Retry-After: {$ref: '#/components/headers/Retry-After'}}
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Internal:
      description: '`internal`: a fault of the server (the log has what it was); `result-corrupt` where a stored result is read: it does not match its checksum.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    StoreUnavailable:
      description: '`store-unavailable`, `store-busy`, `read-only-store`: the job store cannot serve the request now; retry after Retry-After seconds. `store-replaced`: the SQLite file or its WAL was deleted or replaced under the server; writes are refused until a restart.'
      headers: {Retry-After: {$ref: '#/components/headers/Retry-After'}}
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    StorageFull:
      description: '`storage-full`: the database''s disk is full; nothing was written.'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
  schemas:
    Status:
      type: string
      enum: [queued, running, succeeded, failed, cancelled]
    CatalogEntry:
      type: object
      required: [name, description, key_figures]
      properties:
        name: {type: string}
        description: {type: string, description: 'One line: the first clause of the document''s description.'}
        key_figures: {type: object, description: 'The figures an entry is picked by (see the listing route).'}
    CatalogListingVehicles:
      type: object
      required: [vehicles, entries]
      properties:
        vehicles: {type: array, items: {type: string}}
        entries: {type: array, items: {$ref: '#/components/schemas/CatalogEntry'}}
    CatalogListingWinds:
      type: object
      required: [winds, entries]
      properties:
        winds: {type: array, items: {type: string}}
        entries: {type: array, items: {$ref: '#/components/schemas/CatalogEntry'}}
    CatalogListingSurfaces:
      type: object
      required: [surfaces, entries]
      properties:
        surfaces: {type: array, items: {type: string}}
        entries: {type: array, items: {$ref: '#/components/schemas/CatalogEntry'}}
    JobStatus:
      type: object
      required: [id, kind, status, progress, submitted_at, started_at, finished_at, error]
      properties:
        id: {type: string}
        kind: {$ref: '#/components/schemas/Kind'}
        status: {$ref: '#/components/schemas/Status'}
        progress: {type: number, minimum: 0, maximum: 1, description: 'Advanced as bands, representations, wavelengths or Mach numbers finish.'}
        submitted_at: {type: string, format: date-time}
        started_at: {type: [string, 'null'], format: date-time}
        finished_at: {type: [string, 'null'], format: date-time}
        error: {oneOf: [{type: 'null'}, {$ref: '#/components/schemas/Problem'}]}
        shards:
          type: object
          description: 'A job split into shard jobs (a wind_ensemble of more than --shard-profiles profiles): how many have succeeded. The job reads as one: running from its first shard''s start, its progress the shards'' work and then its own aggregation of their results as one more share (never going back), its result''s cache counts the sum of its shards''. GET /v1/jobs?parent=ID lists the shards.'
          required: [done, total]
          properties:
            done: {type: integer, minimum: 0}
            total: {type: integer, minimum: 1}
        parent: {type: string, description: 'A shard job: the id of the job it is part of (DELETE of that job ends it).'}
        shard: {type: integer, minimum: 0, description: 'A shard job: its index in the parent, in profile order.'}
        requeued:
          type: object
          description: 'Why the job last went back to the queue from running (it runs again): worker-crashed (its worker died), worker-unresponsive (its worker sent no heartbeat for --worker-silence-s and was killed; the attempt counts), storage-full (its result met a full disk; it waits for space and the attempt does not count).'
          required: [reason, detail, attempt]
          properties:
            reason: {enum: [worker-crashed, worker-unresponsive, storage-full]}
            detail: {type: string}
            attempt: {type: integer, minimum: 1}
        waiting:
          type: object
          description: 'Present while the job waits for disk space to write its result (reason storage-full): queued again with its attempt spared, or, when the disk is too full even for that, running with its result held by its node until the write succeeds. /v1/health is degraded meanwhile.'
          required: [reason, detail]
          properties:
            reason: {enum: [storage-full]}
            detail: {type: string}
    JobEvent:
      type: object
      description: 'One server-sent event of GET /v1/jobs/{id}/events, decoded: its event name and its data, the job''s status as JSON.'
      required: [event, data]
      properties:
        event: {enum: [status, end], description: 'status while the job is queued or running; end once, when it is finished'}
        data: {$ref: '#/components/schemas/JobStatus'}
    Problem:
      type: object
      required: [type, title, status]
      properties:
        type: {type: string, format: uri, description: 'https://aeroresp.dev/problems/<slug>; each response names its slugs'}
        title: {type: string}
        status: {type: integer}
        detail: {type: string}
        pointer: {type: string, description: 'JSON pointer (RFC 6901) of the offending field'}
    # --- generated by scripts/bundle-openapi from schemas/*.json and CMakeLists.txt: do not edit below ---
    Kind:
      description: "The job kinds (one per schemas/<kind>.job.schema.json)."
      type: "string"
      enum:
        - "extremes"
        - "flutter"
        - "growth_functions"
        - "gust_sweep"
        - "impulse_response"
        - "lifting_surface"
        - "trajectory_response"
        - "turbulence_response"
        - "wind_ensemble"
        - "wind_response"
    Job:
      description: "A job; `kind` selects its schema (also served as /v1/schemas/{kind}.job.schema.json)."
      oneOf:
        - {$ref: "#/components/schemas/ExtremesJob"}
        - {$ref: "#/components/schemas/FlutterJob"}
        - {$ref: "#/components/schemas/GrowthFunctionsJob"}
        - {$ref: "#/components/schemas/GustSweepJob"}
        - {$ref: "#/components/schemas/ImpulseResponseJob"}
        - {$ref: "#/components/schemas/LiftingSurfaceJob"}
        - {$ref: "#/components/schemas/TrajectoryResponseJob"}
        - {$ref: "#/components/schemas/TurbulenceResponseJob"}
        - {$ref: "#/components/schemas/WindEnsembleJob"}
        - {$ref: "#/components/schemas/WindResponseJob"}
      discriminator:
        propertyName: "kind"
        mapping:
          extremes: "#/components/schemas/ExtremesJob"
          flutter: "#/components/schemas/FlutterJob"
          growth_functions: "#/components/schemas/GrowthFunctionsJob"
          gust_sweep: "#/components/schemas/GustSweepJob"
          impulse_response: "#/components/schemas/ImpulseResponseJob"
          lifting_surface: "#/components/schemas/LiftingSurfaceJob"
          trajectory_response: "#/components/schemas/TrajectoryResponseJob"
          turbulence_response: "#/components/schemas/TurbulenceResponseJob"
          wind_ensemble: "#/components/schemas/WindEnsembleJob"
          wind_response: "#/components/schemas/WindResponseJob"
    Result:
      description: "A finished job's result, with \"cache\" {hits, misses}; `kind` selects its schema (also served as /v1/schemas/{kind}.result.schema.json)."
      oneOf:
        - {$ref: "#/components/schemas/ExtremesResult"}
        - {$ref: "#/components/schemas/FlutterResult"}
        - {$ref: "#/components/schemas/GrowthFunctionsResult"}
        - {$ref: "#/components/schemas/GustSweepResult"}
        - {$ref: "#/components/schemas/ImpulseResponseResult"}
        - {$ref: "#/components/schemas/LiftingSurfaceResult"}
        - {$ref: "#/components/schemas/TrajectoryResponseResult"}
        - {$ref: "#/components/schemas/TurbulenceResponseResult"}
        - {$ref: "#/components/schemas/WindEnsembleResult"}
        - {$ref: "#/components/schemas/WindResponseResult"}
      discriminator:
        propertyName: "kind"
        mapping:
          extremes: "#/components/schemas/ExtremesResult"
          flutter: "#/components/schemas/FlutterResult"
          growth_functions: "#/components/schemas/GrowthFunctionsResult"
          gust_sweep: "#/components/schemas/GustSweepResult"
          impulse_response: "#/components/schemas/ImpulseResponseResult"
          lifting_surface: "#/components/schemas/LiftingSurfaceResult"
          trajectory_response: "#/components/schemas/TrajectoryResponseResult"
          turbulence_response: "#/components/schemas/TurbulenceResponseResult"
          wind_ensemble: "#/components/schemas/WindEnsembleResult"
          wind_response: "#/components/schemas/WindResponseResult"
    Definitions_vehicle:
      description: "A catalog vehicle name (GET /v1/vehicles) or an inline vehicle object with the fields of GET /v1/vehicles/{name} (the vehicle parser checks its ranges and names a bad or unknown field by its pointer)."
      type: ["string", "object"]
      minLength: 1
      properties:
        name: {type: "string"}
        description: {type: "string"}
        sources: {description: "where the data come from (free text)"}
        notes: {description: "free text"}
        body:
          description: "The body of revolution: radius at each station (m) from the nose."
          type: "object"
          properties:
            stations_m:
              description: "Stations from the nose, m, strictly increasing from 0; each 0..1000 m (the longest launch vehicles are about 120 m)."
              type: "array"
              items: {type: "number", minimum: 0, maximum: 1000}
              minItems: 2
            radii_m:
              description: "Radius at each station, m; each 0..100 m (the widest launch vehicles are about 9 m across)."
              type: "array"
              items: {type: "number", minimum: 0, maximum: 100}
              minItems: 2
        bands:
          type: "array"
          items: {$ref: "#/components/schemas/Definitions_vehicle_band"}
        stations:
          type: "array"
          items:
            type: "object"
            properties:
              name: {type: "string"}
              station_m:
                description: "Station from the nose, m; 0..1000 m (the longest launch vehicles are about 120 m); it must lie on the body (0..L), checked by the vehicle parser."
                type: "number"
                minimum: 0
                maximum: 1000
              description: {type: "string"}
              source: {type: "string"}
    Definitions_vehicle_band:
      description: "One flight-time band (CR-326 Table II-1 style data); the vehicle parser checks ranges and names a bad field by its pointer."
      type: "object"
      properties:
        flight_time_s:
          description: "The band's flight time, s; 0..1e5 s (lift-off to beyond orbit insertion); within valid_from_s..valid_to_s."
          type: "number"
          minimum: 0
          maximum: 100000
        valid_from_s:
          description: "Start of the flight times the band answers for, s (default flight_time_s - 5); -1e5..1e5 s, at most flight_time_s."
          type: "number"
          minimum: -100000
          maximum: 100000
        valid_to_s:
          description: "End of the flight times the band answers for, s (default flight_time_s + 5); -1e5..2e5 s, at least flight_time_s."
          type: "number"
          minimum: -100000
          maximum: 200000
        altitude_m:
          description: "Altitude, m; 0..1e6 m (the atmosphere's drag ends far below 1,000 km). Needed when velocity_mps or dynamic_pressure_pa is left out (US Standard Atmosphere 1976, defined to 1,000 km)."
          type: "number"
          minimum: 0
          maximum: 1000000
        mach:
          description: "Mach number; 0.01..50 (a band is a flight condition, not the pad; re-entry from the Moon is about Mach 40)."
          type: "number"
          minimum: 0.01
          maximum: 50
        velocity_mps:
          description: "Airspeed, m/s; 1..20,000 m/s (beyond Earth's escape speed, 11.2 km/s)."
          type: "number"
          minimum: 1
          maximum: 20000
        dynamic_pressure_pa:
          description: "Dynamic pressure q = rho V^2 / 2, Pa; 0..1e7 Pa (launch vehicles peak at 30-50 kPa; 10 MPa is a hypersonic missile at sea level)."
          type: "number"
          minimum: 0
          maximum: 10000000
        density_kgpm3:
          description: "Air density, kg/m^3 (informative); 0..100 kg/m^3 (sea-level air is 1.225)."
          type: "number"
          minimum: 0
          maximum: 100
        speed_of_sound_mps:
          description: "Speed of sound, m/s (informative); 100..5,000 m/s (the air's is 270-350 m/s below 100 km)."
          type: "number"
          minimum: 100
          maximum: 5000
        mass_kg:
          description: "Vehicle mass, kg; 0.01..1e8 kg (a model rocket to 20 times a Saturn V's 3e6 kg). Implausible masses for the body's volume are warned about (implausible-vehicle)."
          type: "number"
          minimum: 0.01
          maximum: 100000000
        pitch_inertia_kgm2:
          description: "Pitch moment of inertia about the c.g., kg m^2; 1e-6..1e13 kg m^2 (1e8 kg at a 300 m radius of gyration)."
          type: "number"
          minimum: 1e-06
          maximum: 10000000000000
        cg_station_m:
          description: "Centre of gravity, m from the nose; 0..1000 m and on the body (0..L), checked by the vehicle parser."
          type: "number"
          minimum: 0
          maximum: 1000
        thrust_n:
          description: "Thrust, N; 0..1e9 N (a Saturn V's first stage gives 35 MN)."
          type: "number"
          minimum: 0
          maximum: 1000000000
        swivel_thrust_fraction:
          description: "Fraction of the thrust that swivels (gimballed engines); 0..1."
          type: "number"
          minimum: 0
          maximum: 1
        gimbal_station_m:
          description: "Engine gimbal station, m from the nose; 0..1000 m and on the body (0..L), checked by the vehicle parser."
          type: "number"
          minimum: 0
          maximum: 1000
        gravity_mps2:
          description: "Gravity, m/s^2 (default 9.80665); 0..100 m/s^2 (Jupiter's surface gravity is 24.8)."
          type: "number"
          minimum: 0
          maximum: 100
        axial_acceleration_mps2:
          description: "Axial acceleration, m/s^2 (informative); -1000..1000 m/s^2 (100 g)."
          type: "number"
          minimum: -1000
          maximum: 1000
        bending_modes:
          type: "array"
          items:
            type: "object"
            properties:
              frequency_hz:
                description: "Natural frequency, Hz; 0.001..10,000 Hz (launch vehicles' first bending modes are 1-10 Hz, a small missile's hundreds)."
                type: "number"
                minimum: 0.001
                maximum: 10000
              damping_ratio:
                description: "Structural damping ratio; 0..1 (critical damping; structures have 0.005-0.05)."
                type: "number"
                minimum: 0
                maximum: 1
              generalized_mass_kg:
                description: "Generalized mass of the mode, kg (the shape normalized to 1 at the gimbal); 1e-6..1e12 kg (the vehicle's mass times the square of a deflection of up to 100)."
                type: "number"
                minimum: 1e-06
                maximum: 1000000000000
              shape:
                type: "object"
                properties:
                  stations_m:
                    description: "Stations of the mode shape, m from the nose, strictly increasing; each -1000..1000 m (the body is at most 1000 m long)."
                    type: "array"
                    items: {type: "number", minimum: -1000, maximum: 1000}
                    minItems: 2
                  deflections:
                    description: "Deflection at each station (normalized by the parser to 1 at the gimbal, where it must not be 0); each -1e6..1e6."
                    type: "array"
                    items: {type: "number", minimum: -1000000, maximum: 1000000}
                    minItems: 2
              bending_moment:
                type: "object"
                properties:
                  stations_m:
                    description: "Stations of the moment table, m from the nose, strictly increasing; each -1000..1000 m."
                    type: "array"
                    items: {type: "number", minimum: -1000, maximum: 1000}
                    minItems: 2
                  moment_nm:
                    description: "Bending moment per unit generalized coordinate, N m; each -1e15..1e15 N m (the catalog's reach 1.2e9)."
                    type: "array"
                    items: {type: "number", minimum: -1000000000000000.0, maximum: 1000000000000000.0}
                    minItems: 2
        slosh_modes:
          type: "array"
          items:
            type: "object"
            properties:
              mass_kg:
                description: "Sloshing propellant mass, kg; 1e-6..1e8 kg (at most the vehicle's, warned about beyond it)."
                type: "number"
                minimum: 1e-06
                maximum: 100000000
              station_m:
                description: "Station of the slosh mass, m from the nose; 0..1000 m and on the body (0..L), checked by the vehicle parser."
                type: "number"
                minimum: 0
                maximum: 1000
              frequency_hz:
                description: "Slosh frequency, Hz; 0.001..1000 Hz (large tanks slosh at 0.2-2 Hz)."
                type: "number"
                minimum: 0.001
                maximum: 1000
              damping_ratio:
                description: "Slosh damping ratio; 0..1 (critical damping; baffled tanks have 0.01-0.1)."
                type: "number"
                minimum: 0
                maximum: 1
              tank: {description: "free text"}
        control:
          type: "object"
          properties:
            a0:
              description: "Attitude gain a0, rad/rad; -1000..1000 (CR-326's is about 1)."
              type: "number"
              minimum: -1000
              maximum: 1000
            a1_s:
              description: "Attitude-rate gain a1, s; -1000..1000 s (CR-326's is about 0.7 s)."
              type: "number"
              minimum: -1000
              maximum: 1000
            b0:
              description: "Flow-angle gain b0, rad/rad (default 0); -1000..1000."
              type: "number"
              minimum: -1000
              maximum: 1000
            abar:
              description: "The seven coefficients abar_0..abar_6 of the control's sixth-order actuator and filter polynomial (CR-326 I-7), s^k; each 0..1e12 (a polynomial with a negative coefficient has a root in the right half-plane). With any nonzero, abar_0 and abar_6 must be > 0 and the time scale (abar_6/abar_0)^(1/6) 1e-4..100 s, checked by the vehicle parser."
              type: "array"
              minItems: 7
              maxItems: 7
              items: {type: "number", minimum: 0, maximum: 1000000000000}
            attitude_sensor_station_m:
              description: "Attitude (rate gyro) sensor station, m from the nose; 0..1000 m and on the body (0..L), checked by the vehicle parser."
              type: "number"
              minimum: 0
              maximum: 1000
            flow_sensor_station_m:
              description: "Flow-angle sensor station, m from the nose; 0..1000 m and on the body (0..L), checked by the vehicle parser."
              type: "number"
              minimum: 0
              maximum: 1000
        engine:
          type: "object"
          properties:
            mass_kg:
              description: "Swivelled engine mass, kg (default 0); 0..1e7 kg (at most the vehicle's, warned about beyond it)."
              type: "number"
              minimum: 0
              maximum: 10000000
            first_moment_kgm:
              description: "Engine's first moment of mass about the gimbal, kg m (default 0); -1e9..1e9 kg m (1e7 kg at 100 m)."
              type: "number"
              minimum: -1000000000
              maximum: 1000000000
            inertia_kgm2:
              description: "Engine's moment of inertia about the gimbal, kg m^2 (default 0); 0..1e11 kg m^2."
              type: "number"
              minimum: 0
              maximum: 100000000000
            compliance_stiffness_nm_per_rad:
              description: "Actuator compliance stiffness, N m/rad (omitted: a rigid actuator); 1..1e13 N m/rad (F-1 class actuators are about 1e8-1e9)."
              type: "number"
              minimum: 1
              maximum: 10000000000000
            compliance_damping_nms_per_rad:
              description: "Actuator compliance damping, N m s/rad (default 0); 0..1e13 N m s/rad."
              type: "number"
              minimum: 0
              maximum: 10000000000000
        rk4_schedule:
          type: "object"
          properties:
            dt1_s:
              description: "RK4 step up to t1_s, s (CR-326 Table I: 0.0005 s); 1e-6..1 s, at most t1_s."
              type: "number"
              minimum: 1e-06
              maximum: 1
            t1_s:
              description: "End of the first step's range, s; 1e-6..1000 s, at most t2_s."
              type: "number"
              minimum: 1e-06
              maximum: 1000
            dt2_s:
              description: "RK4 step from t1_s to t2_s, s; 1e-6..1 s."
              type: "number"
              minimum: 1e-06
              maximum: 1
            t2_s:
              description: "End of the second step's range, s; 1e-6..1000 s, at least t1_s."
              type: "number"
              minimum: 1e-06
              maximum: 1000
            dt3_s:
              description: "RK4 step after t2_s, s; 1e-6..1 s."
              type: "number"
              minimum: 1e-06
              maximum: 1
        wind_window:
          type: "object"
          properties:
            from_s:
              description: "Start of the response window, flight time s; 0..1e5 s, before to_s."
              type: "number"
              minimum: 0
              maximum: 100000
            to_s:
              description: "End of the response window, flight time s; 0..1e5 s, after from_s."
              type: "number"
              minimum: 0
              maximum: 100000
            altitude_from_m:
              description: "Lowest altitude of the response window, m; -1000..1e6 m, below altitude_to_m."
              type: "number"
              minimum: -1000
              maximum: 1000000
            altitude_to_m:
              description: "Highest altitude of the response window, m; -1000..1e6 m, above altitude_from_m."
              type: "number"
              minimum: -1000
              maximum: 1000000
            response_increment_m:
              description: "Altitude increment of the sampled responses, m (CR-326: 12.5 m); 0.1..10,000 m."
              type: "number"
              minimum: 0.1
              maximum: 10000
        notes: {description: "free text"}
    Definitions_flight_time_s:
      description: "Flight time selecting the vehicle band (CR-326 bands are valid +-5 s). Range 0..1e5 s: a flight from lift-off to beyond orbit insertion."
      type: "number"
      minimum: 0
      maximum: 100000
    Definitions_aero:
      description: "Aerodynamic representations (docs/design.md §1.4)."
      type: "array"
      items:
        enum: ["II", "PP", "PWLG"]
      minItems: 1
      uniqueItems: true
      default: ["II", "PP", "PWLG"]
    Definitions_positive_duration_s:
      type: "number"
      exclusiveMinimum: 0
    Definitions_output_every:
      description: "Report every n-th time step."
      type: "integer"
      minimum: 1
    Definitions_cache_usage:
      description: "How the job used the impulse-response / growth-function cache: entries found and entries computed (and stored)."
      type: "object"
      required: ["hits", "misses"]
      additionalProperties: false
      properties:
        hits: {type: "integer", minimum: 0}
        misses: {type: "integer", minimum: 0}
    Definitions_number_array:
      type: "array"
      items: {type: "number"}
    Definitions_generalized_forces:
      type: "object"
      properties:
        "N": {type: "number"}
        M: {type: "number"}
        Q:
          type: "array"
          items: {type: "number"}
      required: ["N", "M", "Q"]
      additionalProperties: false
      description: "Normal force, moment about the c.g. and generalized forces of the bending modes (CR-326 II-6..8)."
    Definitions_envelope_point:
      type: "object"
      properties:
        altitude_m: {type: "number"}
        type:
          enum: ["MAX", "MIN"]
        value: {type: "number"}
      required: ["altitude_m", "type", "value"]
      additionalProperties: false
    Definitions_excursion_statistics:
      description: "Extreme-excursion statistics of one response in one window (CR-326 §IV), or an error when the window holds too few envelope extremes."
      oneOf:
        - type: "object"
          properties:
            error: {type: "string"}
          required: ["error"]
          additionalProperties: false
        - type: "object"
          properties:
            count: {type: "integer", minimum: 0}
            candidate_count: {type: "integer", minimum: 0}
            excursions:
              type: "array"
              items: {type: "number"}
            expected_max: {type: "number"}
            expected_max_excursion: {type: "number"}
            gumbel:
              type: "object"
              properties:
                a: {type: "number"}
                b: {type: "number"}
              required: ["a", "b"]
              additionalProperties: false
            local_average: {type: "number"}
            observed_max: {type: "number"}
            points:
              type: "array"
              items: {$ref: "#/components/schemas/Definitions_envelope_point"}
            selected_by:
              description: "automatic (the documented envelope selection) or user (points given in the job)"
              type: "string"
            observed_abs_max:
              type: "number"
              description: "the largest |value|: of every sample of a sampled response, else of the given points (loads are designed to |y|)"
          required:
            - "count"
            - "excursions"
            - "expected_max"
            - "expected_max_excursion"
            - "gumbel"
            - "local_average"
            - "observed_max"
            - "points"
          additionalProperties: false
    Definitions_ratio_table:
      type: "object"
      properties:
        reference:
          enum: ["II", "PP", "PWLG"]
        rows:
          type: "array"
          items:
            type: "object"
            properties:
              flight_time_s: {type: "number"}
              coordinate: {type: "string"}
              representation:
                enum: ["II", "PP", "PWLG"]
              average_ratio:
                type: ["number", "null"]
              observed_max_ratio:
                type: ["number", "null"]
              expected_max_ratio:
                type: ["number", "null"]
              is_reference:
                type: "boolean"
                description: "the reference's own row (its ratios are 1 when given)"
              matched_points:
                type: "integer"
                minimum: 0
                description: "envelope points compared (the same swings in every representation)"
              reason: {type: "string", description: "why a ratio is null (the first of reasons)"}
              reasons:
                type: "object"
                additionalProperties: {type: "string"}
                propertyNames:
                  enum: ["average_ratio", "observed_max_ratio", "expected_max_ratio"]
            required:
              - "flight_time_s"
              - "coordinate"
              - "representation"
              - "average_ratio"
              - "observed_max_ratio"
              - "expected_max_ratio"
            additionalProperties: false
      required: ["reference", "rows"]
      additionalProperties: false
      description: "CR-326 Tables III/IV: each representation's average, observed-maximum and expected-maximum responses over the reference's."
    Definitions_paired_excursion_statistics:
      description: "Statistics of one representation's points of a paired selection (docs/physics/extremes.md): values that cannot be given are null and 'reason' says why."
      type: "object"
      properties:
        points:
          type: "array"
          items: {$ref: "#/components/schemas/Definitions_envelope_point"}
        matched_points: {type: "integer", minimum: 0}
        excursions:
          type: "array"
          items: {type: "number"}
        gumbel:
          type: "object"
          properties:
            a:
              type: ["number", "null"]
            b:
              type: ["number", "null"]
          required: ["a", "b"]
          additionalProperties: false
        local_average:
          type: ["number", "null"]
        expected_max_excursion:
          type: ["number", "null"]
        expected_max:
          type: ["number", "null"]
        observed_max:
          type: ["number", "null"]
        count: {type: "integer", minimum: 0}
        selected_by: {const: "paired"}
        reason: {type: "string"}
        observed_abs_max:
          type: ["number", "null"]
          description: "the largest |value| over every sample of the window (loads are designed to |y|); null when the band's statistics are withheld"
      required:
        - "points"
        - "matched_points"
        - "excursions"
        - "gumbel"
        - "local_average"
        - "expected_max_excursion"
        - "expected_max"
        - "observed_max"
        - "count"
        - "selected_by"
      additionalProperties: false
    Definitions_warnings:
      description: "What may make the answer wrong, each with the field it concerns (JSON pointer into the job) and why; empty when none. Codes: unstable-band (a band's system has a growing root: its statistics are null), implausible-vehicle (a mass, inertia or frequency outside the physical range for the body's size, docs/physics/plausibility.md), inconsistent-mode-data (a mode's moment table does not belong to its frequency), bending-moment-elastic-only (a bending_moment@ coordinate is the modes' share, not the total moment), and the flutter kind's p-k diagnostics (pk-branches-coincide, pk-unconverged)."
      type: "array"
      items:
        type: "object"
        required: ["code", "pointer", "detail"]
        additionalProperties: false
        properties:
          code: {type: "string"}
          pointer: {type: "string", description: "JSON pointer of the job field concerned"}
          detail: {type: "string"}
    Definitions_stability:
      description: "Whether the band's closed-loop system decays: the largest real part of its state matrix's eigenvalues, the translation drift (the free lateral position, a root at the origin) left out; stable when it is at most round-off (1e-9 (1 + max |lambda|) 1/s). No slow divergence is tolerated."
      type: "object"
      required: ["stable", "max_real_part_per_s"]
      additionalProperties: false
      properties:
        stable: {type: "boolean"}
        max_real_part_per_s:
          type: ["number", "null"]
    Definitions_convergence:
      description: "Per requested coordinate: whether the window opens after that coordinate's impulsive responses have settled (within 5 % of their peak), and when they do."
      type: "object"
      additionalProperties:
        type: "object"
        required: ["converged", "settle_time_s"]
        additionalProperties: false
        properties:
          converged: {type: "boolean"}
          settle_time_s: {type: "number"}
    Definitions_descriptions:
      description: "What a coordinate holds and leaves out, by name (given for bending_moment@ coordinates: the elastic, mode-displacement moment)."
      type: "object"
      additionalProperties: {type: "string"}
    ExtremesJob:
      title: "extremes job"
      description: "Extreme-excursion statistics of wind-induced responses in one band window (CR-326 §IV) and the ratio table of each representation to a reference (CR-326 Tables III, IV). See docs/physics/extremes.md."
      type: "object"
      required: ["kind", "sets"]
      additionalProperties: false
      properties:
        kind: {const: "extremes"}
        reference:
          description: "Representation the ratios are taken to (the denominator). When given it must be one of sets; when defaulted and absent from sets, no ratios are reported."
          allOf:
            - {type: "string", minLength: 1}
            - {default: "PWLG"}
        flight_time_s:
          description: "The band the responses belong to; only labels the ratio rows. Range 0..1e5 s."
          type: "number"
          minimum: 0
          maximum: 100000
        selection:
          description: "Parameters of the automatic envelope selection, used for sampled responses. A MAX/MIN pair is dropped while its excursion is below max(min_excursion_fraction * median excursion, min_range_fraction * record range)."
          type: "object"
          additionalProperties: false
          properties:
            min_excursion_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0.25}
            min_range_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0.05}
            min_separation_m:
              allOf:
                - {type: "number", minimum: 0}
                - {default: 0}
            include_record_ends:
              allOf:
                - {type: "boolean"}
                - {default: false}
        sets:
          description: "representation (e.g. II, PP, PWLG) -> coordinate (e.g. eta1) -> selected points or a sampled response."
          type: "object"
          minProperties: 1
          additionalProperties:
            type: "object"
            minProperties: 1
            additionalProperties:
              oneOf:
                - {$ref: "#/components/schemas/ExtremesJob_selected_points"}
                - {$ref: "#/components/schemas/ExtremesJob_sampled_response"}
    ExtremesJob_point:
      type: "object"
      required: ["altitude_m", "value"]
      additionalProperties: false
      properties:
        altitude_m:
          type: "number"
          minimum: -10000000
          maximum: 10000000
          description: "Range -1e7..1e7 m: beyond every trajectory; wider values overflow the excursions' sums."
        value:
          type: "number"
          minimum: -1e+100
          maximum: 1e+100
          description: "Range -1e100..1e100: any unit, with room for the squares of the line fit."
        type:
          description: "Inferred from the neighbouring points when absent."
          enum: ["MAX", "MIN"]
    ExtremesJob_selected_points:
      description: "Envelope extremes chosen by the user (as CR-326 checked them by eye), in increasing altitude, alternating MAX/MIN; used as given."
      type: "object"
      required: ["points"]
      additionalProperties: false
      properties:
        points:
          type: "array"
          items: {$ref: "#/components/schemas/ExtremesJob_point"}
          maxItems: 20000
    ExtremesJob_sampled_response:
      description: "A response sampled against increasing altitude; its envelope extremes are selected automatically (see selection)."
      type: "object"
      required: ["altitude_m", "values"]
      additionalProperties: false
      properties:
        altitude_m:
          type: "array"
          items: {type: "number", minimum: -10000000, maximum: 10000000}
          maxItems: 20000
        values:
          type: "array"
          items: {type: "number", minimum: -1e+100, maximum: 1e+100}
          maxItems: 20000
    ExtremesResult:
      title: "extremes result"
      description: "Extreme-excursion statistics of given response histories and the ratio table (CR-326 §IV, Tables III-IV)."
      type: "object"
      properties:
        kind: {const: "extremes"}
        flight_time_s: {type: "number"}
        selection:
          type: "object"
          description: "The extreme-selection settings the job ran with (its own or the defaults)."
          properties:
            min_excursion_fraction: {type: "number"}
            min_range_fraction: {type: "number"}
            min_separation_m: {type: "number"}
            include_record_ends: {type: "boolean"}
        extremes:
          type: "object"
          additionalProperties:
            type: "object"
            additionalProperties: {$ref: "#/components/schemas/Definitions_excursion_statistics"}
        ratios:
          oneOf:
            - {type: "null"}
            - {$ref: "#/components/schemas/Definitions_ratio_table"}
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
      required: ["kind", "extremes", "cache", "warnings"]
      additionalProperties: false
    FlutterJob:
      title: "flutter job"
      description: "Flutter of a typical section or of a swept cantilever lifting surface (MIT/WADC seed App. I; docs/design.md §1.11): 2-D oscillatory aerodynamics (Theodorsen, linearized supersonic, piston theory) on strips, assumed modes, and the k (V-g) or p-k solution over a speed range at each Mach number. Every branch and every zero of its damping is reported. See docs/physics/flutter-surfaces.md."
      type: "object"
      required: ["kind", "model", "speed"]
      additionalProperties: false
      properties:
        kind: {const: "flutter"}
        model:
          description: "Exactly one of typical_section, swept_surface, or catalog (a name from api/catalog/surfaces, with optional overrides g, modes, strips, aero_chord)."
          oneOf:
            - type: "object"
              required: ["typical_section"]
              additionalProperties: false
              properties:
                typical_section: {$ref: "#/components/schemas/FlutterJob_typical_section"}
            - type: "object"
              required: ["swept_surface"]
              additionalProperties: false
              properties:
                swept_surface: {$ref: "#/components/schemas/FlutterJob_swept_surface"}
            - type: "object"
              required: ["catalog"]
              additionalProperties: false
              properties:
                catalog:
                  type: "string"
                  minLength: 1
                  description: "e.g. sws-3d-87; GET /v1/surfaces lists them."
                g:
                  oneOf:
                    - {type: "number"}
                    - type: "array"
                      items: {type: "number"}
                      maxItems: 13
                modes: {$ref: "#/components/schemas/FlutterJob_modes"}
                strips:
                  enum: ["normal_to_elastic_axis", "streamwise"]
                aero_chord:
                  enum: ["reference", "local"]
                fit:
                  type: "boolean"
                  description: "false: App. I's untuned structure (the measured modes only compared)."
        aerodynamics:
          description: "theodorsen: incompressible (Mach ignored); supersonic: linearized supersonic oscillating airfoil (Garrick & Rubinow), section Mach > 1; piston: first-order piston theory; piston_second_order: with the thickness term; lifting_surface: the supersonic Mach box lifting surface over the whole planform (surfaces only, flight Mach > 1; docs/physics/lifting-surface.md), Q(k) tabulated per Mach number for p-k."
          allOf:
            - enum: ["theodorsen", "supersonic", "piston", "piston_second_order", "lifting_surface"]
            - {default: "theodorsen"}
        thickness:
          description: "aerodynamics lifting_surface: the thickness correction, local (second-order) piston theory applied to the Mach box pressures, Delta p (1 + (gamma+1)/2 M dz_t/dx), for the surface's thickness_ratio (double wedge, ridge at mid-chord)."
          allOf:
            - {type: "boolean"}
            - {default: false}
        lifting_surface_boxes:
          description: "Mach boxes across the semispan for aerodynamics lifting_surface."
          allOf:
            - {type: "integer", minimum: 4, maximum: 64}
            - {default: 16}
        method:
          description: "k: V-g solution (seed eq. 59); pk: p-k with mode tracking."
          allOf:
            - enum: ["k", "pk"]
            - {default: "pk"}
        mach:
          type: "array"
          items:
            type: "number"
            minimum: 0
            maximum: 20
            description: "Range 0..20: linearized supersonic and piston theory end well before Mach 20."
          minItems: 1
          maxItems: 100
          description: "Flight Mach numbers (default [0]; for a catalog surface, the measured flutter Mach number)."
        speed:
          description: "Speeds solved (p-k) or reported (k): typical section U/(b omega_alpha), surfaces m/s; count evenly spaced from..to."
          type: "object"
          required: ["from", "to", "count"]
          additionalProperties: false
          properties:
            from:
              type: "number"
              minimum: 1e-06
              maximum: 1000000
              description: "Range 1e-6..1e6 (m/s for surfaces: beyond orbital speed; U/(b omega_alpha) for the section)."
            to:
              type: "number"
              minimum: 1e-06
              maximum: 1000000
              description: "Range 1e-6..1e6 (as from)."
            count: {type: "integer", maximum: 5000}
        density_kgpm3:
          type: "number"
          minimum: 1e-09
          maximum: 2000
          description: "Air density for surfaces (catalog default: the measured flutter density). Range 1e-9..2000 kg/m^3: from the upper atmosphere to water."
        thickness_ratio:
          description: "t/c of the typical section for second-order piston theory."
          allOf:
            - {type: "number"}
            - {default: 0}
    FlutterJob_typical_section:
      description: "Rigid 2-D section on plunge and pitch springs, optionally with a trailing-edge flap. Speeds are U/(b omega_alpha), frequencies omega/omega_alpha."
      type: "object"
      required: ["a", "x_alpha", "r_alpha", "mu", "sigma"]
      additionalProperties: false
      properties:
        a:
          type: "number"
          minimum: -10
          maximum: 10
          description: "Elastic axis, semichords aft of midchord (-1 leading edge, +1 trailing edge). Range -10..10: an axis within a few chords of the section."
        x_alpha:
          type: "number"
          minimum: -10
          maximum: 10
          description: "Centre of gravity aft of the elastic axis, semichords. Range -10..10 semichords: a centre of gravity within a few chords."
        r_alpha:
          type: "number"
          minimum: 0.001
          maximum: 10
          description: "Radius of gyration about the elastic axis, semichords (> 0, r_alpha^2 > x_alpha^2). Range 0.001..10 semichords: a section's mass lies within a few chords."
        mu:
          type: "number"
          minimum: 0.001
          maximum: 1000000
          description: "Mass ratio m/(pi rho b^2) (> 0; seed eq. 24). Range 0.001..1e6: from a membrane in water to a dense section in the upper atmosphere; beyond them the aerodynamic and inertial terms differ by more than the solution resolves."
        sigma:
          type: "number"
          minimum: 0
          maximum: 1000
          description: "Uncoupled frequency ratio omega_h/omega_alpha (> 0). Range 0..1000: 0 is the free plunge (no spring); above, spring frequencies within three decades of the pitch's."
        g:
          description: "Structural damping of every spring (>= 0). Range 0..1: structural damping of real structures is a few per cent."
          allOf:
            - {type: "number", minimum: 0, maximum: 1}
            - {default: 0}
        flap:
          description: "Trailing-edge flap, Theodorsen's third degree of freedom beta (trailing edge down), on a hinge spring. Adds the coordinate beta; the flap's mass is part of mu, x_alpha and r_alpha."
          type: "object"
          required: ["c", "r_beta", "frequency_ratio"]
          additionalProperties: false
          properties:
            c:
              type: "number"
              minimum: -1
              maximum: 1
              description: "Hinge, semichords aft of midchord (-1 < c < 1). Range -1..1: the hinge lies on the chord."
            x_beta:
              description: "Flap static moment about the hinge per m b: flap c.g. aft of the hinge, semichords, times flap mass / m (0: mass-balanced). Range -10..10 semichords: a flap's static moment about its hinge is a fraction of the chord's."
              allOf:
                - {type: "number", minimum: -10, maximum: 10}
                - {default: 0}
            r_beta:
              type: "number"
              minimum: 0.0001
              maximum: 10
              description: "Flap radius of gyration about the hinge, semichords, r_beta^2 = I_beta/(m b^2) (> 0; the 3 x 3 mass matrix must be positive definite). Range 0.0001..10 semichords."
            frequency_ratio:
              type: "number"
              minimum: 0
              maximum: 1000
              description: "Uncoupled flap frequency omega_beta/omega_alpha (> 0). Range 0..1000: 0 is a free flap; above, spring frequencies within three decades of the pitch's."
    FlutterJob_modes:
      description: "Assumed modes: bending first, then torsion, then rigid pitch about the root axis (seed eq. 1)."
      type: "object"
      additionalProperties: false
      properties:
        bending:
          allOf:
            - {type: "integer", minimum: 0, maximum: 4}
            - {default: 1}
        torsion:
          allOf:
            - {type: "integer", minimum: 0, maximum: 4}
            - {default: 1}
        pitch:
          allOf:
            - {type: "boolean"}
            - {default: false}
        shapes:
          description: "beam_eigenfunctions: uniform clamped-free beam and shaft modes; power_series: eta^(j+1) bending, eta^j torsion; seed_polynomials: eqs. 40-42 (at most 2 bending, 1 torsion)."
          allOf:
            - enum: ["beam_eigenfunctions", "power_series", "seed_polynomials"]
            - {default: "beam_eigenfunctions"}
    FlutterJob_measured_mode:
      type: "object"
      required: ["identity", "frequency_hz"]
      additionalProperties: false
      properties:
        identity:
          enum: ["first_bending", "second_bending", "torsion", "pitch"]
          description: "Matched to the model's mode holding most strain energy in that coordinate (bending1, bending2, torsion1, pitch), frequency order kept."
        frequency_hz: {type: "number"}
        fit:
          description: "false: compared only."
          allOf:
            - {type: "boolean"}
            - {default: true}
    FlutterJob_swept_surface:
      description: "Cantilever surface. Planform streamwise; section properties per metre ALONG the elastic axis in sections NORMAL to it, each root value times (c/c_root)^exponent (taper_exponents). Speeds in m/s, frequencies in Hz."
      type: "object"
      required:
        - "semispan_m"
        - "root_chord_m"
        - "tip_chord_m"
        - "sweep_deg"
        - "elastic_axis_chord_fraction"
        - "cg_chord_fraction"
        - "mass_kg_per_m"
        - "inertia_kgm2_per_m"
      additionalProperties: false
      properties:
        semispan_m:
          type: "number"
          minimum: 0.001
          maximum: 1000
          description: "Root to tip, normal to the free stream. Range 0.001..1000 m: from a wind-tunnel model to the largest wing."
        root_chord_m:
          type: "number"
          minimum: 0.001
          maximum: 1000
          description: "Streamwise root chord. Range 0.001..1000 m."
        tip_chord_m:
          type: "number"
          minimum: 0
          maximum: 1000
          description: "Streamwise tip chord. Range 0..1000 m."
        sweep_deg:
          type: "number"
          minimum: -85
          maximum: 85
          description: "Sweep of the elastic axis, positive back (|sweep| < 80). Range -85..85 degrees: the elastic axis keeps a span."
        elastic_axis_chord_fraction:
          type: "number"
          description: "Elastic axis aft of the leading edge, fraction of chord."
        cg_chord_fraction:
          type: "number"
          description: "Section centre of gravity aft of the leading edge, fraction of chord."
        mass_kg_per_m:
          type: "number"
          minimum: 0
          maximum: 1000000
          description: "Mass per metre of elastic axis at the root. Range 0..1e6 kg/m."
        inertia_kgm2_per_m:
          type: "number"
          minimum: 0
          maximum: 1000000
          description: "Pitch inertia about the elastic axis per metre of elastic axis at the root. Range 0..1e6 kg m^2/m."
        ei_nm2:
          type: "number"
          minimum: 0
          maximum: 10000000000000
          description: "Bending stiffness at the root (needed without frequencies_hz). Range 0..1e13 N m^2 (a steel spar of metres' depth is about 1e11)."
        gj_nm2:
          type: "number"
          minimum: 0
          maximum: 10000000000000
          description: "Torsional stiffness at the root (needed without frequencies_hz). Range 0..1e13 N m^2."
        taper_exponents:
          description: "Each property varies as (c/c_root)^exponent along the span; 0 (default) keeps it constant. The seed's stabilizers: mass 2, inertia 4, ei 4, gj 4."
          type: "object"
          additionalProperties: false
          properties:
            mass: {type: "number"}
            inertia: {type: "number"}
            ei: {type: "number"}
            gj: {type: "number"}
        modes: {$ref: "#/components/schemas/FlutterJob_modes"}
        frequencies_hz:
          description: "Uncoupled frequencies of the assumed modes: stiffness K = diag(omega^2 M_jj) as in the seed's determinants. Without it the stiffness is by Rayleigh-Ritz from ei_nm2, gj_nm2 and pitch.stiffness_nm_per_rad."
          type: "object"
          additionalProperties: false
          properties:
            bending:
              type: "array"
              items:
                type: "number"
                minimum: 0.001
                maximum: 100000
                description: "Range 0.001..1e5 Hz."
              maxItems: 4
            torsion:
              type: "array"
              items:
                type: "number"
                minimum: 0.001
                maximum: 100000
                description: "Range 0.001..1e5 Hz."
              maxItems: 4
            pitch:
              type: "number"
              minimum: 0.001
              maximum: 100000
              description: "Range 0.001..1e5 Hz."
        pitch:
          description: "Rigid pitch about a root axis normal to the root chord."
          type: "object"
          required: ["axis_offset_m"]
          additionalProperties: false
          properties:
            axis_offset_m:
              type: "number"
              description: "d: pitch axis aft of the elastic axis at the root, streamwise."
            inertia_kgm2:
              type: "number"
              description: "Total pitch inertia about the pitch axis (surface and root fitting, seed Table 3); at least the surface's own."
            stiffness_nm_per_rad:
              type: "number"
              description: "Pitch spring, 1/C_phi (seed eq. 65); for Rayleigh-Ritz."
            fitting_inertia_share:
              description: "Share s of the inertia beyond the surface's own (inertia_kgm2 minus the surface's) that is the root fitting's, on the pitch diagonal; fitted when measured_modes declare pitched modes."
              allOf:
                - {type: "number", minimum: 0, maximum: 1}
                - {default: 1}
            root_bending_flexibility_rad_per_nm:
              description: "C_r: root bending compliance of the pitched hardware, in series with the first bending mode for a tip load (1/K_b1 + l^2 C_r); fitted when measured_modes declare pitched modes."
              allOf:
                - {type: "number", minimum: 0}
                - {default: 0}
        measured_modes:
          description: "Vibration tests the structure is fitted to (fit true): the coupled still-air frequencies of the locked (cantilever) and the pitched configuration, each with its identity. Free parameters: the stiffness of each coordinate a locked mode names (and a pitched mode of a coordinate the locked test lacks), then the pitch-inertia share and the root bending flexibility. The result's structure.fit reports each parameter, each mode's residual and energy fractions."
          type: "object"
          additionalProperties: false
          properties:
            locked:
              type: "array"
              maxItems: 9
              items: {$ref: "#/components/schemas/FlutterJob_measured_mode"}
            pitched:
              type: "array"
              maxItems: 9
              items: {$ref: "#/components/schemas/FlutterJob_measured_mode"}
        fit:
          description: "Fit the structure to measured_modes (false: only compare them)."
          allOf:
            - {type: "boolean"}
            - {default: true}
        generalized_mass:
          type: "array"
          maxItems: 13
          items:
            type: "array"
            maxItems: 13
            items: {type: "number"}
          description: "M given directly (n x n, one row per mode, symmetric positive definite); with generalized_stiffness, replaces the assumed modes' mass and stiffness."
        generalized_stiffness:
          type: "array"
          maxItems: 13
          items:
            type: "array"
            maxItems: 13
            items: {type: "number"}
          description: "K given directly (n x n, symmetric); with generalized_mass."
        g:
          description: "Structural damping: one value for every mode, or one per mode."
          oneOf:
            - {type: "number"}
            - type: "array"
              items: {type: "number"}
              maxItems: 13
        strips:
          description: "normal_to_elastic_axis: velocity-component method, Mach M cos(sweep), swept-strip terms (eqs. 26-35); streamwise: strip theory at Mach M."
          allOf:
            - enum: ["normal_to_elastic_axis", "streamwise"]
            - {default: "normal_to_elastic_axis"}
        aero_chord:
          description: "reference: the seed's rectangular replacement, semichord at reference_span_fraction; local: the local chord and reduced frequency at every quadrature station."
          allOf:
            - enum: ["reference", "local"]
            - {default: "reference"}
        reference_span_fraction:
          description: "Span station of b_ref (the seed's b_0.75)."
          allOf:
            - {type: "number"}
            - {default: 0.75}
        thickness_ratio:
          description: "t/c for second-order piston theory (double wedge). Range 0..0.5: thin-airfoil theory's sections."
          allOf:
            - {type: "number", minimum: 0, maximum: 0.5}
            - {default: 0}
    FlutterResult:
      title: "flutter result"
      description: "Branches (one per mode and Mach number) of damping and frequency against speed, every zero of damping (onsets and restabilizations, the seed's 'buckets'), the lowest onset per Mach number, and for a catalog surface what was measured with the computed/measured ratios. Units: typical section speed U/(b omega_alpha) and frequency omega/omega_alpha; surfaces m/s and Hz (see units)."
      type: "object"
      required:
        - "kind"
        - "method"
        - "aerodynamics"
        - "units"
        - "model"
        - "structure"
        - "branches"
        - "flutter"
        - "boundary"
        - "warnings"
      additionalProperties: false
      properties:
        kind: {const: "flutter"}
        method:
          enum: ["k", "pk"]
        aerodynamics: {type: "string"}
        units:
          type: "object"
          required: ["speed", "frequency"]
          additionalProperties: false
          properties:
            speed: {type: "string"}
            frequency: {type: "string"}
        model:
          type: "object"
          required: ["type"]
          properties:
            type:
              enum: ["typical_section", "swept_surface"]
            stiffness:
              enum: ["uncoupled_frequencies", "rayleigh_ritz", "fitted_to_measured_modes", "given"]
            coordinates:
              type: "array"
              items: {type: "string"}
            natural_frequencies_hz:
              type: "array"
              items: {type: "number"}
            reference_semichord_m: {type: "number"}
            reference_frequency_hz: {type: "number"}
            elastic_axis_length_m: {type: "number"}
            thickness:
              type: "boolean"
              description: "lifting surface: the local piston thickness correction was applied."
            generalized_mass:
              type: "array"
              items:
                type: "array"
                items: {type: "number"}
        density_kgpm3: {type: "number"}
        structure:
          description: "The structure the solution uses: its still-air (coupled) modes with their identities and strain-energy fractions, and the fit to the declared measured modes (null without them)."
          type: "object"
          required: ["configuration", "coupled_frequencies_hz", "mode_identity", "fit"]
          properties:
            configuration:
              enum: ["locked", "pitched", "typical_section"]
            coupled_frequencies_hz:
              type: ["array", "null"]
              items: {type: "number"}
              description: "null for the (dimensionless) typical section: see coupled_frequency_ratios."
            coupled_frequency_ratios:
              type: "array"
              items: {type: "number"}
              description: "Typical section: omega/omega_alpha."
            mode_identity:
              type: "array"
              items: {type: "string"}
            reason: {type: "string", description: "Why coupled_frequencies_hz or fit is null."}
            energy_fractions:
              type: "array"
              items:
                type: "object"
                additionalProperties: {type: "number"}
            fit:
              oneOf:
                - {type: "null"}
                - type: "object"
                  required: ["fitted", "parameters", "modes"]
                  properties:
                    fitted: {type: "boolean"}
                    iterations: {type: "integer"}
                    parameters:
                      type: "array"
                      items:
                        type: "object"
                        required: ["name", "value", "unit"]
                        properties:
                          name: {type: "string"}
                          value: {type: "number"}
                          unit: {type: "string"}
                          start: {type: "number"}
                          uncoupled_frequency_hz: {type: "number"}
                          fitting_inertia_kgm2: {type: "number"}
                    modes:
                      type: "array"
                      items: {$ref: "#/components/schemas/FlutterResult_fitted_mode"}
        branches:
          type: "array"
          items:
            type: "object"
            required: ["mach", "mode", "dominant_coordinate", "points"]
            additionalProperties: false
            properties:
              mach: {type: "number"}
              mode: {type: "integer", minimum: 1}
              dominant_coordinate:
                type: "string"
                description: "Largest component of the mode at its first reported point."
              points:
                type: "array"
                items: {$ref: "#/components/schemas/FlutterResult_point"}
        flutter:
          type: "array"
          items: {$ref: "#/components/schemas/FlutterResult_crossing"}
        boundary:
          description: "Per Mach number the lowest onset in the speed range (speed null: none)."
          type: "array"
          items:
            oneOf:
              - {$ref: "#/components/schemas/FlutterResult_crossing"}
              - type: "object"
                required: ["mach", "speed"]
                additionalProperties: false
                properties:
                  mach: {type: "number"}
                  speed: {type: "null"}
        warnings:
          $ref: "#/components/schemas/Definitions_warnings"
          description: "p-k branches that collapsed onto one root (a lost mode: pk-branches-coincide) and unconverged p-k points (pk-unconverged)."
        catalog: {type: "string"}
        measured:
          type: "object"
          additionalProperties: true
          description: "The catalog's measured data (seed App. II Tables 1-4), as in api/catalog/surfaces."
        computed_vs_measured:
          oneOf:
            - {type: "null"}
            - type: "object"
              required: ["mach", "speed_ratio", "frequency_ratio"]
              additionalProperties: false
              properties:
                mach: {type: "number"}
                speed_ratio: {type: "number", description: "computed / measured flutter speed"}
                frequency_ratio: {type: "number", description: "computed / measured flutter frequency"}
                still_air_frequencies:
                  type: "array"
                  description: "The still-air frequencies against the vibration tests, by identity."
                  items:
                    type: "object"
                    required: ["identity", "measured_hz", "computed_hz", "ratio"]
                    additionalProperties: false
                    properties:
                      identity: {type: "string"}
                      measured_hz: {type: "number"}
                      computed_hz:
                        type: ["number", "null"]
                      ratio:
                        type: ["number", "null"]
                      reason: {type: "string"}
                mechanism:
                  type: ["string", "null"]
                  description: "The onset's participation.mechanism."
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
    FlutterResult_point:
      type: "object"
      required: ["speed", "damping", "frequency", "reduced_frequency"]
      additionalProperties: false
      properties:
        speed: {type: "number"}
        damping:
          type: "number"
          description: "g: V-g the structural damping needed for neutral motion, p-k 2 Re(p)/Im(p); > 0 unstable."
        frequency: {type: "number"}
        reduced_frequency: {type: "number", description: "k = omega b_ref / U."}
    FlutterResult_crossing:
      type: "object"
      required:
        - "mach"
        - "speed"
        - "frequency"
        - "reduced_frequency"
        - "mode"
        - "onset"
        - "speed_index"
        - "frequency_ratio"
      additionalProperties: false
      properties:
        mach: {type: "number"}
        speed: {type: "number"}
        frequency: {type: "number"}
        reduced_frequency: {type: "number"}
        mode:
          type: "integer"
          minimum: 1
          description: "Branch, ranked by frequency at its first point (1 = lowest)."
        onset:
          type: "boolean"
          description: "true: damping turns positive with increasing speed (flutter); false: the branch restabilizes."
        speed_index:
          type: "number"
          description: "U/(b_ref omega_ref), the seed's V/(b omega_alpha)."
        frequency_ratio: {type: "number", description: "omega/omega_ref."}
        participation:
          description: "What the flutter mode is made of: strain-energy fractions by coordinate and by still-air mode (structure.coupled_frequencies_hz), and the mechanism: the still-air modes' identities holding at least 20 %, largest first (null: no mode shape at the crossing)."
          oneOf:
            - {type: "null"}
            - type: "object"
              required: ["coordinates", "still_air_modes", "mechanism"]
              additionalProperties: false
              properties:
                coordinates:
                  type: "object"
                  additionalProperties: {type: "number"}
                still_air_modes:
                  type: "array"
                  items:
                    type: "object"
                    required: ["mode", "identity", "frequency_hz", "fraction"]
                    additionalProperties: false
                    properties:
                      mode: {type: "integer"}
                      identity: {type: "string"}
                      frequency_hz: {type: "number"}
                      fraction: {type: "number"}
                mechanism: {type: "string"}
    FlutterResult_fitted_mode:
      type: "object"
      required:
        - "configuration"
        - "identity"
        - "measured_hz"
        - "computed_hz"
        - "residual"
        - "fitted"
      properties:
        configuration:
          enum: ["locked", "pitched"]
        identity: {type: "string"}
        measured_hz: {type: "number"}
        computed_hz:
          type: ["number", "null"]
        residual:
          type: ["number", "null"]
          description: "computed / measured - 1"
        fitted: {type: "boolean"}
        mode:
          type: "integer"
          description: "The matched still-air mode of the configuration (1 = lowest)."
        computed_identity:
          type: "string"
          description: "Identity of the matched mode's dominant coordinate."
        energy_fractions:
          type: "object"
          additionalProperties: {type: "number"}
        reason: {type: "string"}
    GrowthFunctionsJob:
      title: "growth_functions job"
      description: "Generalized wind forces N, M and Q_m against time for a unit step or unit impulse wind, per aerodynamic representation (CR-326 App. II)."
      type: "object"
      required: ["kind", "vehicle", "flight_time_s", "input", "t_end_s", "dt_s"]
      additionalProperties: false
      properties:
        kind: {const: "growth_functions"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        flight_time_s: {$ref: "#/components/schemas/Definitions_flight_time_s"}
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        input:
          description: "Unit step wind (indicial, per m/s) or unit impulse wind (impulsive, per (m/s) s)."
          enum: ["step", "impulse"]
        t_end_s:
          description: "End of the record."
          type: "number"
          exclusiveMinimum: 0
          maximum: 60
        dt_s: {$ref: "#/components/schemas/Definitions_positive_duration_s"}
        method:
          description: "Closed-form integrals per conic region (CR-326) or general quadrature over tabulated mode shapes."
          enum: ["closed_form", "quadrature"]
        output_every: {$ref: "#/components/schemas/Definitions_output_every"}
    GrowthFunctionsResult:
      title: "growth_functions result"
      description: "Generalized gust forces N, M, Q_m against time for each representation (CR-326 App. II; Figs. 1-6)."
      type: "object"
      properties:
        kind: {const: "growth_functions"}
        vehicle: {type: "string"}
        flight_time_s: {type: "number"}
        input:
          enum: ["step", "impulse"]
        method:
          enum: ["closed_form", "quadrature"]
        flow:
          type: "object"
          properties:
            mach: {type: "number"}
            velocity_mps: {type: "number"}
            dynamic_pressure_pa: {type: "number"}
            altitude_m: {type: "number"}
            cg_station_m: {type: "number"}
          required: ["mach", "velocity_mps", "dynamic_pressure_pa", "altitude_m", "cg_station_m"]
          additionalProperties: false
        units:
          type: "object"
          additionalProperties: {type: "string"}
        time_s:
          type: "array"
          items: {type: "number"}
        series:
          type: "object"
          propertyNames:
            enum: ["II", "PP", "PWLG"]
          additionalProperties:
            oneOf:
              - type: "object"
                properties:
                  "N":
                    type: "array"
                    items: {type: "number"}
                  M:
                    type: "array"
                    items: {type: "number"}
                  Q:
                    type: "array"
                    items:
                      type: "array"
                      items: {type: "number"}
                required: ["N", "M", "Q"]
                additionalProperties: false
              - type: "object"
                properties:
                  delta: {$ref: "#/components/schemas/Definitions_generalized_forces"}
                required: ["delta"]
                additionalProperties: false
                description: "II impulse: a delta at tau = 0 with these weights."
        steady_state: {$ref: "#/components/schemas/Definitions_generalized_forces"}
        events:
          type: "object"
          properties:
            region_entry_s:
              type: "array"
              items: {type: "number"}
            region_exit_s:
              type: "array"
              items: {type: "number"}
            total_immersion_s: {type: "number"}
            steady_s:
              type: "object"
              propertyNames:
                enum: ["II", "PP", "PWLG"]
              additionalProperties: {type: "number"}
          required: ["region_entry_s", "region_exit_s", "total_immersion_s", "steady_s"]
          additionalProperties: false
        mode_fits:
          type: "array"
          items:
            type: "object"
            properties:
              mode: {type: "integer"}
              regions:
                type: "array"
                items:
                  type: "object"
                  properties:
                    x_start_m: {type: "number"}
                    x_end_m: {type: "number"}
                    a: {type: "number"}
                    b_per_m: {type: "number"}
                    c_per_m2: {type: "number"}
                    max_abs_error: {type: "number"}
                  required: ["x_start_m", "x_end_m", "a", "b_per_m", "c_per_m2", "max_abs_error"]
                  additionalProperties: false
            required: ["mode", "regions"]
            additionalProperties: false
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
      required:
        - "kind"
        - "vehicle"
        - "flight_time_s"
        - "input"
        - "method"
        - "flow"
        - "units"
        - "time_s"
        - "series"
        - "steady_state"
        - "events"
        - "mode_fits"
        - "cache"
        - "warnings"
      additionalProperties: false
    GustSweepJob:
      title: "gust_sweep job"
      description: "Sinusoidal gust wavelength sweep of one bending mode (Lockheed N-3C-70-2 §4-5, docs/design.md §1.10): per wavelength the largest gust-induced generalized force and the largest response after the given number of gust cycles, with resonance and the critical/optimum Strouhal numbers. method single_mode is the report's one-degree-of-freedom analysis with lumped attached-flow, separated-flow and fin loads; method coupled convolves the band's full coupled model (rigid body, bending, slosh, control) impulsive responses with the finite sinusoid and reports every coordinate's maximum."
      type: "object"
      required: ["kind", "vehicle", "flight_time_s", "mode", "amplitude_mps"]
      oneOf:
        - required: ["wavelength_m"]
          properties:
            wavelength_m: {}
        - required: ["lb_over_lg"]
          properties:
            lb_over_lg: {}
      additionalProperties: false
      properties:
        kind: {const: "gust_sweep"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        flight_time_s: {$ref: "#/components/schemas/Definitions_flight_time_s"}
        mode:
          description: "Bending mode number (1-based) of the band."
          type: "integer"
          minimum: 1
        amplitude_mps:
          description: "Gust amplitude dW_g (m/s), eq. 4.16. At most 1000 m/s: design gusts are tens of m/s; the response is linear in it but its products overflow far beyond."
          type: "number"
          maximum: 1000
          exclusiveMinimum: 0
        wavelength_m:
          description: "Gust wavelengths L_g swept, m (linear spacing)."
          $ref: "#/components/schemas/GustSweepJob_sweep"
        lb_over_lg:
          description: "Alternatively L_b*/L_g swept (linear spacing), L_b* = characteristic_length_m."
          $ref: "#/components/schemas/GustSweepJob_sweep"
        cycles:
          description: "Number of gust cycles nu the vehicle flies through (the gust is zero after nu L_g)."
          allOf:
            - {type: "integer", minimum: 1, maximum: 1000}
            - {default: 3}
        method:
          description: "single_mode (the report's analysis, closed form) or coupled (full coupled model of the band)."
          allOf:
            - enum: ["single_mode", "coupled"]
            - {default: "single_mode"}
        aero:
          description: "Gust penetration: PP (each station meets the gust x/U after the nose) or II (all at once). coupled also accepts PWLG and a list."
          allOf:
            - oneOf:
                - enum: ["II", "PP", "PWLG"]
                - {$ref: "#/components/schemas/Definitions_aero"}
            - {default: "PP"}
        solution:
          description: "single_mode only: closed_form (exact solution of eq. 4.34, default) or time_domain (RK4, 400 steps per shortest period: the cross-check, slower)."
          allOf:
            - enum: ["closed_form", "time_domain"]
            - {default: "closed_form"}
        reference_area_m2:
          description: "Reference area S of the load coefficients; default the base area. Range 1e-6..1e6 m^2."
          type: "number"
          minimum: 1e-06
          maximum: 1000000
        reference_length_m:
          description: "Reference length c of the axial-force-moment coefficients; default the base diameter. Range 0.001..1e4 m."
          type: "number"
          minimum: 0.001
          maximum: 10000
        characteristic_length_m:
          description: "L_b* of eqs. 5.3-5.6; default the body length L_b. Range 0.001..1e4 m."
          type: "number"
          minimum: 0.001
          maximum: 10000
        max_lump_length_m:
          description: "Cut area-changing sections longer than this into pieces, one lumped load each (0: one per section, the report's rule). At most 1e4 m; a length cutting the body into more than 10,000 lumps is refused (finer than any mode resolves)."
          allOf:
            - {type: "number", maximum: 10000, minimum: 0}
            - {default: 0}
        structural_damping_ratio:
          description: "Override of the mode's structural damping ratio zeta."
          type: "number"
          minimum: 0
          exclusiveMaximum: 1
        separated_flow:
          description: "single_mode only: regions of separated flow with static load derivatives (eqs. 4.1-4.8, 4.27-4.30), on S (moments on S c)."
          type: "array"
          items:
            type: "object"
            required: ["separation_station_m", "load_station_m", "convection_velocity_ratio"]
            additionalProperties: false
            properties:
              name: {type: "string", description: "Label, e.g. escape-tower wake."}
              separation_station_m:
                type: "number"
                minimum: 0
                description: "x_N, where the flow separates (the generator)."
              load_station_m:
                type: "number"
                minimum: 0
                description: "x_bar, where the lumped separated load acts (aft of x_N)."
              reattachment_station_m:
                type: "number"
                minimum: 0
                description: "End of the region: area-changing sections lumped in [x_N, this] carry (U_bar/U)^2 of their attached-flow load (4.29). Omit to leave them alone."
              convection_velocity_ratio:
                type: "number"
                exclusiveMinimum: 0
                maximum: 1
                description: "U_bar/U, mean convection velocity in the region over the free stream's."
              dcn_dalpha_s:
                description: "dC_N/dalpha_s per rad: local angle at x_bar. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
              dcn_dalpha_n:
                description: "dC_N/dalpha_N per rad: angle at the generator, lagged. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
              dcn_dy_per_m:
                description: "dC_N/dy per m: wake displacement relative to the station, lagged. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
              dcma_dalpha_s:
                description: "Axial-force moment derivative dC_mA/dalpha_s per rad. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
              dcma_dalpha_n:
                description: "dC_mA/dalpha_N per rad. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
              dcma_dy_per_m:
                description: "dC_mA/dy per m. Range -1000..1000."
                allOf:
                  - {type: "number", minimum: -1000, maximum: 1000}
                  - {default: 0}
        fins:
          description: "single_mode only: fins as an equivalent section at their trailing edge."
          type: "object"
          required: ["normal_force_slope_per_rad", "trailing_edge_station_m"]
          additionalProperties: false
          properties:
            normal_force_slope_per_rad:
              type: "number"
              minimum: -1000
              maximum: 1000
              description: "C_N_alpha of the fins on S, per rad. Range -1000..1000 per rad."
            trailing_edge_station_m: {type: "number", minimum: 0}
        entry_state:
          description: "single_mode only: the mode's deflection (m at the gimbal) and rate at gust entry, whose free response is superposed (4.48-4.49)."
          type: "object"
          additionalProperties: false
          properties:
            displacement_m:
              description: "Range -1000..1000 m."
              allOf:
                - {type: "number", minimum: -1000, maximum: 1000}
                - {default: 0}
            velocity_mps:
              description: "Range -1000..1000 m/s."
              allOf:
                - {type: "number", minimum: -1000, maximum: 1000}
                - {default: 0}
        coupled:
          description: "coupled only: record and step of the convolution."
          type: "object"
          additionalProperties: false
          properties:
            tail_s:
              description: "Record length after the gust ends."
              allOf:
                - {type: "number", minimum: 0, maximum: 60}
                - {default: 5}
            max_step_s:
              description: "Largest convolution step (also at most a 40th of the gust period)."
              allOf:
                - {type: "number", exclusiveMinimum: 0, maximum: 0.02}
                - {default: 0.004}
        coordinates:
          type: "array"
          minItems: 1
          maxItems: 64
          items:
            type: "string"
            pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            description: "A model coordinate or a load indicator (docs/physics/load-indicators.md)."
          description: "Coupled method only: the coordinates whose maxima each row reports (default: every model coordinate)."
    GustSweepJob_sweep:
      type: "object"
      required: ["from", "to", "count"]
      additionalProperties: false
      properties:
        from: {type: "number", exclusiveMinimum: 0, description: "First value (inclusive)."}
        to:
          type: "number"
          exclusiveMinimum: 0
          description: "Last value (inclusive), >= from."
        count:
          type: "integer"
          minimum: 1
          maximum: 20000
          description: "Evenly spaced values from..to; 1 needs from = to."
    GustSweepResult:
      title: "gust_sweep result"
      description: "One row per gust wavelength, with the inputs that set the answer (band, mode, damping split, U, L_b*)."
      type: "object"
      required:
        - "kind"
        - "vehicle"
        - "flight_time_s"
        - "method"
        - "aero"
        - "mode"
        - "velocity_mps"
        - "dynamic_pressure_pa"
        - "characteristic_length_m"
        - "damping"
        - "cycles"
        - "amplitude_mps"
        - "loads"
        - "rows"
        - "resonance_wavelength_m"
        - "strouhal"
        - "extreme_force_wavelengths_m"
        - "units"
        - "stability"
        - "warnings"
      additionalProperties: false
      properties:
        kind: {const: "gust_sweep"}
        vehicle: {type: "string"}
        flight_time_s: {type: "number"}
        method:
          enum: ["single_mode", "coupled"]
        aero:
          type: "array"
          items:
            enum: ["II", "PP", "PWLG"]
          minItems: 1
        mode:
          type: "object"
          required: ["number", "frequency_hz", "generalized_mass_kg"]
          additionalProperties: false
          properties:
            number: {type: "integer", minimum: 1}
            frequency_hz: {type: "number"}
            generalized_mass_kg: {type: "number", description: "With the shape normalized to 1 at the gimbal."}
        velocity_mps: {type: "number", description: "U of the band."}
        dynamic_pressure_pa: {type: "number"}
        reference_area_m2: {type: "number"}
        reference_length_m: {type: "number"}
        characteristic_length_m:
          type: "number"
          description: "L_b* used for lb_over_lg and the Strouhal numbers."
        body_length_m: {type: "number"}
        damping:
          description: "zeta_T = structural + aerodynamic (eq. 4.34); D sums the qdot/U coefficients of eq. 4.31."
          type: "object"
          required: ["structural", "aerodynamic", "total"]
          additionalProperties: false
          properties:
            structural: {type: "number"}
            aerodynamic: {type: "number"}
            total: {type: "number"}
            d_attached: {type: "number"}
            d_separated: {type: "number"}
            d_fins: {type: "number"}
        aerodynamic_stiffness_ratio:
          type: "number"
          description: "B sum K / omega^2 (eq. 4.33): the quasi-steady aerodynamic stiffness over the structural one, neglected in the response (4.34) and reported to show it may be."
        cycles: {type: "integer"}
        amplitude_mps: {type: "number"}
        loads:
          description: "Lumped generalized gust forces P(t) = sum C_n W_g(t - dt_n)/U (eq. 4.35)."
          type: "array"
          items:
            type: "object"
            required: ["source", "station_m", "delay_s", "coefficient_n"]
            additionalProperties: false
            properties:
              source:
                enum: ["attached", "separated_local", "separated_lagged", "fins"]
              station_m: {type: "number"}
              delay_s: {type: "number"}
              coefficient_n:
                type: "number"
                description: "Generalized force per unit gust angle W/U, N per rad."
        rows:
          type: "array"
          items:
            type: "object"
            required:
              - "wavelength_m"
              - "lb_over_lg"
              - "gust_frequency_hz"
              - "max_generalized_force"
              - "max_response"
              - "at_resonance"
            additionalProperties: false
            properties:
              wavelength_m: {type: "number"}
              lb_over_lg: {type: "number"}
              gust_frequency_hz: {type: "number"}
              max_generalized_force: {type: "number", minimum: 0, description: "max_t |P(t)|, N."}
              max_generalized_force_time_s: {type: "number"}
              max_response:
                type: ["number", "null"]
                minimum: 0
                description: "max_t |q(t)| of the mode, m at the gimbal (coupled: of its eta coordinate, first representation); null when the band is unstable (see warnings)."
              max_response_time_s: {type: "number"}
              at_resonance: {type: "boolean", description: "|omega_g - omega| <= zeta_T omega."}
              coordinates:
                description: "coupled only: max_t |R(t)| of every coordinate per representation."
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: ["number", "null"]
        resonance_wavelength_m: {type: "number", description: "2 pi U / omega (eq. 5.1)."}
        strouhal:
          type: "object"
          required: ["actual", "critical", "optimum"]
          additionalProperties: false
          properties:
            actual: {type: "number", description: "(omega/2 pi) L_b*/U."}
            critical: {$ref: "#/components/schemas/GustSweepResult_numbers"}
            optimum: {$ref: "#/components/schemas/GustSweepResult_numbers"}
        extreme_force_wavelengths_m:
          type: "object"
          required: ["max", "min"]
          additionalProperties: false
          properties:
            max: {$ref: "#/components/schemas/GustSweepResult_numbers"}
            min: {$ref: "#/components/schemas/GustSweepResult_numbers"}
        coupled:
          type: "object"
          additionalProperties: false
          properties:
            tail_s: {type: "number"}
            max_step_s: {type: "number"}
            impulse_record_s: {type: "number"}
        units:
          type: "object"
          additionalProperties: {type: "string"}
        stability:
          $ref: "#/components/schemas/Definitions_stability"
          description: "coupled: the band's model; single_mode: the mode's oscillator with zeta_T."
        descriptions: {$ref: "#/components/schemas/Definitions_descriptions"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
    GustSweepResult_numbers:
      type: "array"
      items: {type: "number"}
    ImpulseResponseJob:
      title: "impulse_response job"
      description: "Impulsive (unit impulse wind) or indicial (unit step wind) responses of every generalized coordinate of a band's equations of motion, per aerodynamic representation (CR-326 §III.C, Figs. 7-24)."
      type: "object"
      required: ["kind", "vehicle", "flight_time_s", "input"]
      additionalProperties: false
      properties:
        kind: {const: "impulse_response"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        flight_time_s: {$ref: "#/components/schemas/Definitions_flight_time_s"}
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        input:
          description: "Unit impulse wind (responses per (m/s) s) or unit step wind (per m/s)."
          enum: ["impulse", "step"]
        duration_s:
          description: "Length of the record (CR-326 used 20 s)."
          allOf:
            - {type: "number", exclusiveMinimum: 0, maximum: 120}
            - {default: 20}
        integrator:
          description: "exact: matrix exponential with the forcing held as `hold` says (quadratic by default; the default integrator); rk4-paper: fourth-order Runge-Kutta on CR-326 Table I's steps."
          allOf:
            - enum: ["exact", "rk4-paper"]
            - {default: "exact"}
        hold:
          description: "exact only: how the forcing is held between grid points; quadratic (third order, default) or first_order."
          allOf:
            - enum: ["quadratic", "first_order"]
            - {default: "quadratic"}
        output_dt_s:
          description: "Spacing of the reported histories (events are found on the integration grid). At most 10 s: coarser than every mode's period says nothing of the response."
          allOf:
            - {type: "number", maximum: 10, exclusiveMinimum: 0}
            - {default: 0.01}
        rk4_refinement:
          description: "rk4-paper only: divide every Table I step by this."
          allOf:
            - {type: "integer", minimum: 1, maximum: 100}
            - {default: 1}
        include_state_space:
          description: "Also export the band's linear model x' = F x + G u."
          allOf:
            - {type: "boolean"}
            - {default: false}
        include_events:
          allOf:
            - {type: "boolean"}
            - {default: true}
        load_indicators:
          type: "array"
          maxItems: 64
          items:
            type: "string"
            pattern: "^(alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            description: "A load indicator (docs/physics/load-indicators.md): alpha, alpha_sensor, alpha_wind, q_alpha, lateral_displacement@S, lateral_acceleration@S or bending_moment@S with S a station the vehicle names (its 'stations') or metres from the nose."
          description: "Load indicators reported beside every model coordinate in `responses`; an impulse input's deltas at t = 0 go to `load_indicator_deltas`."
    ImpulseResponseResult:
      title: "impulse_response result"
      description: "Indicial or impulsive responses of the coupled model per representation and coordinate (CR-326 Figs. 7-24), their events, jumps (Tables IX, X), steady states (Tables XI, XII), decay and the system's roots."
      type: "object"
      properties:
        kind: {const: "impulse_response"}
        vehicle: {type: "string"}
        flight_time_s: {type: "number"}
        input:
          enum: ["step", "impulse"]
        integrator:
          enum: ["exact", "rk4-paper"]
        units:
          type: "object"
          additionalProperties: {type: "string"}
        time_s:
          type: "array"
          items: {type: "number"}
        responses:
          type: "object"
          propertyNames:
            enum: ["II", "PP", "PWLG"]
          additionalProperties:
            type: "object"
            propertyNames:
              pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            additionalProperties:
              type: "array"
              items: {type: "number"}
        initial_conditions:
          type: "object"
          propertyNames:
            enum: ["II", "PP", "PWLG"]
          additionalProperties:
            type: "object"
            propertyNames:
              pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            additionalProperties: {type: "number"}
        steady_state:
          oneOf:
            - {type: "null"}
            - type: "object"
              propertyNames:
                pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
              additionalProperties: {type: "number"}
        decay:
          type: "object"
          propertyNames:
            enum: ["II", "PP", "PWLG"]
          additionalProperties:
            type: "object"
            propertyNames:
              pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            additionalProperties: {type: "number"}
        eigenvalues:
          type: "array"
          items:
            type: "object"
            properties:
              re: {type: "number"}
              im: {type: "number"}
              frequency_hz: {type: "number"}
              damping_ratio: {type: "number"}
              label: {type: "string"}
              role: {type: "string"}
            required: ["re", "im", "frequency_hz", "damping_ratio", "label", "role"]
            additionalProperties: false
        events:
          type: "object"
          propertyNames:
            enum: ["II", "PP", "PWLG"]
          additionalProperties:
            type: "object"
            propertyNames:
              pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
            additionalProperties:
              type: "array"
              items:
                type: "object"
                properties:
                  t_s: {type: "number"}
                  value: {type: "number"}
                  type:
                    enum: ["MAX", "MIN", "CROSS"]
                required: ["t_s", "value", "type"]
                additionalProperties: false
        state_space:
          type: "object"
          properties:
            states:
              type: "array"
              items: {type: "string"}
            inputs:
              type: "array"
              items: {type: "string"}
            F:
              type: "array"
              items:
                type: "array"
                items: {type: "number"}
            G:
              type: "array"
              items:
                type: "array"
                items: {type: "number"}
          required: ["states", "inputs", "F", "G"]
          additionalProperties: false
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        load_indicator_units:
          type: "object"
          description: "The unit of each load indicator asked for (load_indicators)."
          additionalProperties: {type: "string"}
        load_indicator_deltas:
          type: "object"
          description: "Impulse input: per representation, each load indicator's delta at t = 0 (weight; an acceleration's from the velocity jump, the flow angle's 1/U), which the histories, for t > 0, leave out."
          additionalProperties:
            type: "object"
            additionalProperties: {type: "number"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        stability: {$ref: "#/components/schemas/Definitions_stability"}
        descriptions: {$ref: "#/components/schemas/Definitions_descriptions"}
      required:
        - "kind"
        - "vehicle"
        - "flight_time_s"
        - "input"
        - "integrator"
        - "units"
        - "time_s"
        - "responses"
        - "initial_conditions"
        - "steady_state"
        - "decay"
        - "eigenvalues"
        - "cache"
        - "warnings"
        - "stability"
      additionalProperties: false
    LiftingSurfaceJob:
      title: "lifting_surface job"
      description: "Unsteady supersonic lifting-surface aerodynamics of a trapezoidal planform (Mach box method with diaphragm and wake boxes; docs/physics/lifting-surface.md): steady lift and moment slopes and centre of pressure of the whole mirrored wing with their convergence in box count, span load, generalized aerodynamic forces Q_ij(k) of rigid plunge and pitch or of a flutter model's assumed modes, and pressure-jump distributions. Coordinates: x streamwise aft from the root leading edge, y spanwise from the root; symmetric motions of the mirrored wing."
      type: "object"
      required: ["kind", "mach", "reduced_frequencies"]
      additionalProperties: false
      oneOf:
        - required: ["planform"]
          properties:
            planform: {}
        - required: ["model"]
          properties:
            model: {}
      properties:
        kind: {const: "lifting_surface"}
        planform:
          description: "Half-wing planform: streamwise root and tip chords, straight leading edge."
          type: "object"
          required: ["root_chord_m", "tip_chord_m", "semispan_m", "sweep_le_deg"]
          additionalProperties: false
          properties:
            root_chord_m:
              type: "number"
              minimum: 0.001
              maximum: 1000
              description: "> 0. Range 0.001..1000 m: from a wind-tunnel model to the largest wing."
            tip_chord_m:
              type: "number"
              minimum: 0
              maximum: 1000
              description: ">= 0 (0: pointed tip, e.g. a delta wing). Range 0..1000 m."
            semispan_m:
              type: "number"
              minimum: 0.001
              maximum: 1000
              description: "> 0, root to tip normal to the stream. Range 0.001..1000 m: from a wind-tunnel model to the largest wing."
            sweep_le_deg:
              type: "number"
              minimum: -80
              maximum: 80
              description: "Leading-edge sweep, positive back (|sweep| < 80). Range -80..80 degrees."
        model:
          description: "A flutter model instead of a planform: its swept_surface (the flutter job's format) or a catalog surface; its assumed modes are used with \"modes\": \"model\"."
          oneOf:
            - type: "object"
              required: ["swept_surface"]
              additionalProperties: false
              properties:
                swept_surface: {$ref: "#/components/schemas/FlutterJob_swept_surface"}
            - type: "object"
              required: ["catalog"]
              additionalProperties: false
              properties:
                catalog:
                  type: "string"
                  minLength: 1
                  description: "e.g. sws-3d-87; GET /v1/surfaces lists them."
                modes: {$ref: "#/components/schemas/FlutterJob_modes"}
        mach:
          type: "number"
          maximum: 20
          description: "Flight Mach number (> 1). At most 20: the linearized supersonic flow of the method ends well before."
        reduced_frequencies:
          type: "array"
          minItems: 1
          maxItems: 200
          items: {type: "number", maximum: 100, minimum: 0}
          description: "k = omega b_ref / U on the reference semichord (0: steady). At most 100: a box resolves k of a few units at most, and beyond it the pressures are noise."
        reference_semichord_m:
          type: "number"
          minimum: 0.0001
          maximum: 1000
          description: "b_ref of k (default: the model's b_ref, the semichord at its reference span station; for a planform half the mean aerodynamic chord). Range 0.0001..1000 m."
        modes:
          description: "rigid: plunge (1 m down) and pitch (1 rad nose up) about pitch_axis_m; model: the flutter model's assumed modes."
          allOf:
            - enum: ["rigid", "model"]
            - {default: "rigid"}
        pitch_axis_m:
          description: "Spanwise pitch axis and moment reference, streamwise from the root leading edge. Range -1e4..1e4 m."
          allOf:
            - {type: "number", minimum: -10000, maximum: 10000}
            - {default: 0}
        boxes:
          description: "Mach boxes across the semispan (dy = s/boxes, dx = beta dy)."
          allOf:
            - {type: "integer", minimum: 4, maximum: 200}
            - {default: 20}
    LiftingSurfaceResult:
      title: "lifting_surface result"
      description: "Mach box lifting surface: steady coefficients of the whole mirrored wing (C_La per rad on the whole wing's area, C_ma per rad about pitch_axis_m on the mean aerodynamic chord, centre of pressure from the root leading edge), their values on coarser grids and the Richardson estimate, the span load c c_l per rad, Q_ij(k) of the half wing in dynamic-pressure form (F_i = q Sum_j Q_ij q_j; A = Q b_ref^2/(2 pi k^2) in the seed's normalization) and Delta p/q at five strips for every motion and k."
      type: "object"
      required:
        - "kind"
        - "method"
        - "source"
        - "mach"
        - "beta"
        - "planform"
        - "grid"
        - "reference_semichord_m"
        - "pitch_axis_m"
        - "steady"
        - "steady_reference"
        - "convergence"
        - "span_load"
        - "modes"
        - "generalized_forces"
        - "pressure_jump"
        - "warnings"
      additionalProperties: false
      properties:
        kind: {const: "lifting_surface"}
        method: {const: "mach_box"}
        source: {type: "string"}
        mach: {type: "number"}
        beta: {type: "number"}
        planform:
          type: "object"
          required:
            - "root_chord_m"
            - "tip_chord_m"
            - "semispan_m"
            - "sweep_le_deg"
            - "sweep_te_deg"
            - "aspect_ratio"
            - "area_m2"
            - "mean_aerodynamic_chord_m"
            - "leading_edge"
            - "trailing_edge"
          properties:
            root_chord_m: {type: "number"}
            tip_chord_m: {type: "number"}
            semispan_m: {type: "number"}
            sweep_le_deg: {type: "number"}
            sweep_te_deg: {type: "number"}
            mean_aerodynamic_chord_m: {type: "number"}
            leading_edge:
              enum: ["subsonic", "supersonic"]
            trailing_edge:
              enum: ["subsonic", "supersonic"]
            area_m2: {type: "number", description: "whole mirrored wing"}
            aspect_ratio: {type: "number", description: "whole mirrored wing"}
        grid:
          type: "object"
          required:
            - "spanwise_boxes"
            - "dx_m"
            - "dy_m"
            - "rows"
            - "columns"
            - "wing_boxes"
            - "diaphragm_boxes"
            - "wake_boxes"
          properties:
            spanwise_boxes: {type: "integer", minimum: 1}
            dx_m: {type: "number"}
            dy_m: {type: "number"}
            rows: {type: "integer", minimum: 0}
            columns: {type: "integer", minimum: 0}
            wing_boxes: {type: "integer", minimum: 0}
            diaphragm_boxes: {type: "integer", minimum: 0}
            wake_boxes: {type: "integer", minimum: 0}
        reference_semichord_m: {type: "number"}
        pitch_axis_m: {type: "number"}
        steady: {$ref: "#/components/schemas/LiftingSurfaceResult_steady"}
        steady_reference:
          type: "object"
          required: ["area_m2", "chord_m", "moment_axis_m"]
          properties:
            area_m2: {type: "number"}
            chord_m: {type: "number"}
            moment_axis_m: {type: "number"}
        convergence:
          type: "object"
          required: ["levels", "extrapolated"]
          properties:
            levels:
              type: "array"
              items: {$ref: "#/components/schemas/LiftingSurfaceResult_steady"}
            extrapolated:
              oneOf:
                - {type: "null"}
                - {$ref: "#/components/schemas/LiftingSurfaceResult_steady"}
              description: "2 C(N) - C(N/2): the method converges like 1/N"
        span_load:
          type: "array"
          items:
            type: "object"
            required: ["y_m", "chord_m", "ccl_per_rad", "cl_per_rad"]
            properties:
              y_m: {type: "number"}
              chord_m: {type: "number"}
              ccl_per_rad: {type: "number"}
              cl_per_rad: {type: "number"}
        modes:
          type: "array"
          items: {type: "string"}
        generalized_forces:
          type: "array"
          items:
            type: "object"
            required: ["reduced_frequency", "Q_real", "Q_imag"]
            properties:
              reduced_frequency: {type: "number"}
              Q_real: {$ref: "#/components/schemas/LiftingSurfaceResult_matrix"}
              Q_imag: {$ref: "#/components/schemas/LiftingSurfaceResult_matrix"}
              A_real: {$ref: "#/components/schemas/LiftingSurfaceResult_matrix"}
              A_imag: {$ref: "#/components/schemas/LiftingSurfaceResult_matrix"}
        pressure_jump:
          type: "array"
          items:
            type: "object"
            required: ["reduced_frequency", "motion", "strips"]
            properties:
              reduced_frequency: {type: "number"}
              motion: {type: "string"}
              strips:
                type: "array"
                items:
                  type: "object"
                  required: ["y_m", "leading_edge_x_m", "trailing_edge_x_m", "x_m", "dcp_real", "dcp_imag"]
                  properties:
                    y_m: {type: "number"}
                    leading_edge_x_m: {type: "number"}
                    trailing_edge_x_m: {type: "number"}
                    x_m: {$ref: "#/components/schemas/Definitions_number_array"}
                    dcp_real: {$ref: "#/components/schemas/Definitions_number_array"}
                    dcp_imag: {$ref: "#/components/schemas/Definitions_number_array"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
    LiftingSurfaceResult_steady:
      type: "object"
      required: ["cl_alpha_per_rad", "cm_alpha_per_rad", "center_of_pressure_m"]
      properties:
        cl_alpha_per_rad: {type: "number"}
        cm_alpha_per_rad:
          type: "number"
          description: "nose-up moment about pitch_axis_m, on the mean aerodynamic chord"
        center_of_pressure_m: {type: "number", description: "streamwise from the root leading edge"}
        spanwise_boxes: {type: "integer"}
    LiftingSurfaceResult_matrix:
      type: "array"
      items:
        type: "array"
        items: {type: "number"}
    TrajectoryResponseJob:
      title: "trajectory_response job"
      description: "A vehicle flying through a wind profile with its coefficients (mass, inertia, velocity, Mach number, dynamic pressure, modes, slosh, control) interpolated between its flight-time bands, or frozen at one band for comparison: the state advanced through flight time by a time-varying integrator (fourth-order Runge-Kutta), the wind forces of each representation with penetration and lift growth following the distance travelled (docs/physics/trajectory.md). Vertical flight: the altitude follows the velocity from the bands' altitude at the start."
      type: "object"
      required: ["kind", "vehicle", "wind", "flight_time_s"]
      additionalProperties: false
      properties:
        kind: {const: "trajectory_response"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        wind: {$ref: "#/components/schemas/Wind"}
        flight_time_s:
          description: "The flight, from and to (s), within the vehicle's band times (coefficients are interpolated, never extrapolated). The wind must cover the altitudes flown."
          type: "object"
          required: ["from", "to"]
          additionalProperties: false
          properties:
            from: {type: "number", minimum: 0, maximum: 10000}
            to: {type: "number", minimum: 0, maximum: 10000}
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        reference:
          description: "Representation the ratio rows divide by (CR-326 used PWLG)."
          allOf:
            - enum: ["II", "PP", "PWLG"]
            - {default: "PWLG"}
        coordinates:
          description: "Coordinates to report (default every physical coordinate of the model)."
          type: "array"
          items:
            type: "string"
            pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
          minItems: 1
          maxItems: 64
          uniqueItems: true
        coefficients:
          description: "\"interpolated\" (default): every coefficient varies linearly in flight time between the vehicle's bands. {\"frozen_at_s\": T}: every coefficient held at the band of flight time T, the altitude rising at that band's velocity (CR-326's frozen band)."
          allOf:
            - oneOf:
                - {const: "interpolated"}
                - type: "object"
                  required: ["frozen_at_s"]
                  additionalProperties: false
                  properties:
                    frozen_at_s: {type: "number", minimum: 0, maximum: 10000}
            - {default: "interpolated"}
        output_dt_s:
          description: "Output step of the histories (s); the integration step is this divided into steps of at most 4 ms."
          allOf:
            - {type: "number", exclusiveMinimum: 0, maximum: 10}
            - {default: 0.05}
        compare_frozen:
          description: "Also fly each band inside the flight with its coefficients frozen (from the flight's start altitude at the band's velocity) over its window, and compare their maxima with the trajectory's."
          allOf:
            - {type: "boolean"}
            - {default: false}
    TrajectoryResponseResult:
      title: "trajectory_response result"
      description: "Histories of a flight through a wind with interpolated (or frozen) coefficients, their maxima, the ratios on the paired extremes of the whole flight, the frozen stability along the flight and, with compare_frozen, the frozen bands over their windows."
      type: "object"
      properties:
        kind: {const: "trajectory_response"}
        vehicle: {type: "string"}
        wind:
          type: "object"
          properties:
            component: {type: "string"}
            altitude_range_m:
              type: "array"
              items: {type: "number"}
          required: ["component", "altitude_range_m"]
          additionalProperties: false
        flight_time_s:
          type: "object"
          properties:
            from: {type: "number"}
            to: {type: "number"}
          required: ["from", "to"]
          additionalProperties: false
        coefficients:
          oneOf:
            - {const: "interpolated"}
            - type: "object"
              properties:
                frozen_at_s: {type: "number"}
              required: ["frozen_at_s"]
              additionalProperties: false
        units:
          type: "object"
          additionalProperties: {type: "string"}
        integration:
          type: "object"
          description: "The time-varying integrator: classical Runge-Kutta, fourth order, at step_s."
          properties:
            method: {const: "rk4"}
            order: {type: "integer"}
            step_s: {type: "number"}
            steps: {type: "integer"}
            output_dt_s: {type: "number"}
          required: ["method", "order", "step_s", "steps", "output_dt_s"]
          additionalProperties: false
        band_times_s:
          description: "The bands the coefficients came from."
          type: "array"
          items: {type: "number"}
        history:
          type: "object"
          properties:
            time_s:
              type: "array"
              items: {type: "number"}
            altitude_m:
              type: "array"
              items: {type: "number"}
            responses:
              type: "object"
              description: "representation -> coordinate -> values at time_s"
              additionalProperties:
                type: "object"
                additionalProperties:
                  type: "array"
                  items: {type: "number"}
          required: ["time_s", "altitude_m", "responses"]
          additionalProperties: false
        maxima:
          type: "object"
          properties:
            rows:
              type: "array"
              items:
                type: "object"
                required:
                  - "representation"
                  - "coordinate"
                  - "observed_max"
                  - "observed_abs_max"
                  - "time_s"
                  - "altitude_m"
                properties:
                  representation: {type: "string"}
                  coordinate: {type: "string"}
                  observed_max: {type: "number"}
                  observed_abs_max: {type: "number"}
                  time_s:
                    type: ["number", "null"]
                  altitude_m:
                    type: ["number", "null"]
                  flight_time_s: {type: "number"}
                additionalProperties: false
          required: ["rows"]
          additionalProperties: false
        ratios: {$ref: "#/components/schemas/Definitions_ratio_table"}
        stability:
          type: "object"
          properties:
            bands:
              type: "array"
              items:
                type: "object"
                properties:
                  flight_time_s: {type: "number"}
                  max_real_part_per_s: {type: "number"}
                  stable: {type: "boolean"}
                  altitude_m: {type: "number"}
                  table_altitude_m: {type: "number"}
                required:
                  - "flight_time_s"
                  - "max_real_part_per_s"
                  - "stable"
                  - "altitude_m"
                  - "table_altitude_m"
                additionalProperties: false
            bounded: {type: "boolean"}
            basis: {type: "string"}
          required: ["bands", "bounded", "basis"]
          additionalProperties: false
        frozen:
          type: "object"
          properties:
            bands:
              type: "array"
              items:
                type: "object"
                properties:
                  flight_time_s: {type: "number"}
                  window_m:
                    type: "array"
                    items: {type: "number"}
                  time_s:
                    type: "array"
                    items: {type: "number"}
                  altitude_m:
                    type: "array"
                    items: {type: "number"}
                  responses:
                    type: "object"
                    description: "representation -> coordinate -> values at time_s"
                    additionalProperties:
                      type: "object"
                      additionalProperties:
                        type: "array"
                        items: {type: "number"}
                required: ["flight_time_s", "window_m", "time_s", "altitude_m", "responses"]
                additionalProperties: false
            maxima:
              type: "object"
              properties:
                rows:
                  type: "array"
                  items:
                    type: "object"
                    required:
                      - "representation"
                      - "coordinate"
                      - "observed_max"
                      - "observed_abs_max"
                      - "time_s"
                      - "altitude_m"
                    properties:
                      representation: {type: "string"}
                      coordinate: {type: "string"}
                      observed_max: {type: "number"}
                      observed_abs_max: {type: "number"}
                      time_s:
                        type: ["number", "null"]
                      altitude_m:
                        type: ["number", "null"]
                      flight_time_s: {type: "number"}
                    additionalProperties: false
              required: ["rows"]
              additionalProperties: false
            comparison:
              type: "object"
              properties:
                rows:
                  type: "array"
                  items:
                    type: "object"
                    properties:
                      representation: {type: "string"}
                      coordinate: {type: "string"}
                      trajectory_abs_max: {type: "number"}
                      frozen_abs_max: {type: "number"}
                      ratio:
                        type: ["number", "null"]
                    required:
                      - "representation"
                      - "coordinate"
                      - "trajectory_abs_max"
                      - "frozen_abs_max"
                      - "ratio"
                    additionalProperties: false
              required: ["rows"]
              additionalProperties: false
          required: ["bands", "maxima", "comparison"]
          additionalProperties: false
        warnings:
          type: "array"
          items:
            type: "object"
            properties:
              code: {type: "string"}
              pointer: {type: "string"}
              detail: {type: "string"}
            required: ["code", "pointer", "detail"]
            additionalProperties: false
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
      required:
        - "kind"
        - "vehicle"
        - "wind"
        - "flight_time_s"
        - "coefficients"
        - "units"
        - "integration"
        - "band_times_s"
        - "history"
        - "maxima"
        - "ratios"
        - "stability"
        - "warnings"
        - "cache"
      additionalProperties: false
    TurbulenceResponseJob:
      title: "turbulence_response job"
      description: "Responses of each band to continuous lateral turbulence (von Karman or Dryden, one-sided, frozen and convected at the band velocity) with penetration and lift growth exact through the Fourier transforms of the impulsive growth functions: H(f), PSDs, rms, zero-crossing rates, Rice's exceedance, the level exceeded with a probability in a duration, ratios against the reference representation and the adequacy-of-immersion table (docs/physics/turbulence.md)."
      type: "object"
      required: ["kind", "vehicle", "flight_times_s", "spectrum", "frequency_hz"]
      additionalProperties: false
      properties:
        kind: {const: "turbulence_response"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        flight_times_s:
          description: "Bands to run (each must exist in the vehicle)."
          type: "array"
          items: {type: "number", minimum: 0, maximum: 100000, description: "Range 0..1e5 s."}
          minItems: 1
          maxItems: 20
          uniqueItems: true
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        coordinates:
          description: "Outputs to report: model coordinates and the load indicators alpha (rigid-body angle of attack at the c.g.), alpha_sensor (flexible, at the flow sensor), alpha_wind (the wind's part v/U) and q_alpha (default phi, every eta, beta_c, alpha, q_alpha)."
          type: "array"
          items:
            type: "string"
            pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
          minItems: 1
          maxItems: 40
          uniqueItems: true
        reference:
          description: "Representation the ratios and the adequacy table compare with."
          allOf:
            - enum: ["II", "PP", "PWLG"]
            - {default: "PWLG"}
        spectrum:
          type: "object"
          required: ["sigma_mps", "scale_m"]
          additionalProperties: false
          properties:
            form:
              description: "MIL-F-8785C / MIL-HDBK-1797 lateral forms."
              allOf:
                - enum: ["von_karman", "dryden"]
                - {default: "von_karman"}
            sigma_mps:
              description: "rms of the lateral turbulence component, m/s. A number, or a table against altitude evaluated (linearly) at each band's altitude."
              oneOf:
                - type: "number"
                  minimum: 1e-06
                  maximum: 100
                  description: "Range 1e-6..100 m/s: severe turbulence is about 7 m/s rms; below 1e-6 every response is below the output's resolution."
                - type: "object"
                  required: ["altitude_m", "values"]
                  additionalProperties: false
                  properties:
                    altitude_m:
                      type: "array"
                      items:
                        type: "number"
                        minimum: -1000
                        maximum: 200000
                        description: "Range -1000..200000 m: the atmosphere."
                      minItems: 2
                      maxItems: 1000
                    values:
                      type: "array"
                      items:
                        type: "number"
                        minimum: 1e-06
                        maximum: 100
                        description: "Range 1e-6..100 m/s: severe turbulence is about 7 m/s rms; below 1e-6 every response is below the output's resolution."
                      minItems: 2
                      maxItems: 1000
            scale_m:
              description: "Lateral scale length L of MIL-F-8785C, m. A number, or a table against altitude evaluated (linearly) at each band's altitude."
              oneOf:
                - type: "number"
                  minimum: 0.01
                  maximum: 1000000
                  description: "Range 0.01..1e6 m: MIL-F-8785C scales are 50..2500 m."
                - type: "object"
                  required: ["altitude_m", "values"]
                  additionalProperties: false
                  properties:
                    altitude_m:
                      type: "array"
                      items:
                        type: "number"
                        minimum: -1000
                        maximum: 200000
                        description: "Range -1000..200000 m: the atmosphere."
                      minItems: 2
                      maxItems: 1000
                    values:
                      type: "array"
                      items:
                        type: "number"
                        minimum: 0.01
                        maximum: 1000000
                        description: "Range 0.01..1e6 m: MIL-F-8785C scales are 50..2500 m."
                      minItems: 2
                      maxItems: 1000
        frequency_hz:
          type: "object"
          required: ["from", "to"]
          additionalProperties: false
          properties:
            from:
              type: "number"
              minimum: 1e-06
              description: "At least 1e-6 Hz: a period of 11 days, far below every mode; the log grid needs a finite decade count."
            to: {type: "number", exclusiveMinimum: 0, maximum: 1000}
            count:
              allOf:
                - {type: "integer", minimum: 3, maximum: 20000}
                - {default: 2000}
            spacing:
              allOf:
                - enum: ["log", "linear"]
                - {default: "log"}
        exceedance:
          type: "object"
          additionalProperties: false
          properties:
            duration_s:
              description: "At most 1e9 s (30 years)."
              allOf:
                - {type: "number", maximum: 1000000000, exclusiveMinimum: 0}
                - {default: 10}
            probability:
              allOf:
                - {type: "number", exclusiveMinimum: 0, exclusiveMaximum: 1}
                - {default: 0.01}
        include_spectra:
          description: "Report H(f), the input PSD and the response PSDs (large)."
          allOf:
            - {type: "boolean"}
            - {default: true}
        output_stride:
          description: "Report every n-th grid frequency in the spectra (the statistics always use the whole grid)."
          allOf:
            - {type: "integer", minimum: 1, maximum: 1000}
            - {default: 1}
        verify:
          description: "Check H at 16 frequencies against the transform of the time-domain impulsive response and the LU resolvent."
          allOf:
            - {type: "boolean"}
            - {default: true}
    TurbulenceResponseResult:
      title: "turbulence_response result"
      description: "Per band: rms and zero-crossing rates {representation: {coordinate: value}}, Rice exceedance levels, ratios, H(0), coupled modes, the adequacy-of-immersion table, the two-way check of H and (optionally) H(f) and the PSDs."
      type: "object"
      required:
        - "kind"
        - "vehicle"
        - "normalisation"
        - "frequency_grid"
        - "units"
        - "bands"
        - "warnings"
      properties:
        kind: {const: "turbulence_response"}
        vehicle: {type: "string"}
        normalisation: {type: "string"}
        frequency_grid:
          type: "object"
          properties:
            from_hz: {type: "number"}
            to_hz: {type: "number"}
            count: {type: "integer"}
            spacing: {type: "string"}
            output_stride: {type: "integer"}
        units:
          type: "object"
          additionalProperties: {type: "string"}
        bands:
          type: "array"
          items:
            type: "object"
            required:
              - "flight_time_s"
              - "altitude_m"
              - "velocity_mps"
              - "spectrum"
              - "rms"
              - "zero_crossing_rate_hz"
              - "exceedance"
              - "statistics"
              - "ratios"
              - "steady_state"
              - "modes"
              - "stability"
            properties:
              flight_time_s: {type: "number"}
              altitude_m: {type: "number"}
              velocity_mps: {type: "number"}
              mach: {type: "number"}
              dynamic_pressure_pa: {type: "number"}
              spectrum:
                type: "object"
                required: ["form", "sigma_mps", "scale_m"]
                properties:
                  form:
                    enum: ["von_karman", "dryden"]
                  sigma_mps: {type: "number"}
                  scale_m: {type: "number"}
                  zero_frequency_psd: {type: "number"}
              rms:
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: ["number", "null"]
                description: "{representation: {coordinate: rms}} in the coordinate's unit, tails beyond the grid included."
              zero_crossing_rate_hz:
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: ["number", "null"]
                description: "Rice's N0 = sqrt(m2/m0), upward zero crossings per second."
              exceedance:
                type: "object"
                required: ["duration_s", "probability", "level"]
                properties:
                  duration_s: {type: "number"}
                  probability: {type: "number"}
                  level:
                    type: "object"
                    additionalProperties:
                      type: "object"
                      additionalProperties:
                        type: ["number", "null"]
                  abs_level:
                    type: "object"
                    additionalProperties:
                      type: "object"
                      additionalProperties:
                        type: ["number", "null"]
                    description: "The level |y| exceeded (a crossing of +y or -y) with the probability within the duration: Rice's rate doubled for the symmetric Gaussian response. Loads are designed to |y|."
              statistics:
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: "object"
                    required:
                      - "rms"
                      - "variance_in_grid"
                      - "variance_below_grid"
                      - "variance_above_grid"
                      - "zero_crossing_rate_hz"
                    properties:
                      rms: {type: "number"}
                      variance_in_grid: {type: "number"}
                      variance_below_grid: {type: "number"}
                      variance_above_grid: {type: "number"}
                      zero_crossing_rate_hz: {type: "number"}
              ratios:
                type: "object"
                required: ["reference", "rms", "level_exceeded"]
                properties:
                  reference: {type: "string"}
                  rms:
                    type: "object"
                    additionalProperties:
                      type: "object"
                      additionalProperties:
                        type: ["number", "null"]
                  level_exceeded:
                    type: "object"
                    additionalProperties:
                      type: "object"
                      additionalProperties:
                        type: ["number", "null"]
              steady_state:
                type: "object"
                additionalProperties:
                  type: ["number", "null"]
              modes:
                type: "array"
                items:
                  type: "object"
                  required: ["mode", "frequency_hz", "damping_ratio"]
                  properties:
                    mode: {type: "string"}
                    frequency_hz: {type: "number"}
                    damping_ratio: {type: "number"}
              adequacy:
                type: "object"
                required: ["reference", "tolerance", "rows"]
                properties:
                  reference:
                    enum: ["II", "PP", "PWLG"]
                  tolerance: {type: "number"}
                  rows:
                    type: "array"
                    items:
                      type: "object"
                      required: ["coordinate", "rms_ratio", "first_difference_hz", "suffices", "modes"]
                      properties:
                        coordinate: {type: "string"}
                        rms_ratio: {type: "number"}
                        first_difference_hz:
                          type: ["number", "null"]
                        suffices: {type: "boolean"}
                        modes:
                          type: "array"
                          items:
                            type: "object"
                            properties:
                              mode: {type: "string"}
                              frequency_hz: {type: "number"}
                              magnitude_ratio: {type: "number"}
                              phase_difference_deg: {type: "number"}
                              relative_difference: {type: "number"}
                              suffices: {type: "boolean"}
              check:
                type: "object"
                required:
                  - "frequencies_hz"
                  - "tolerance"
                  - "impulsive_response_transform"
                  - "lu_resolvent"
                  - "agrees"
                properties:
                  frequencies_hz: {$ref: "#/components/schemas/Definitions_number_array"}
                  tolerance: {type: "number"}
                  impulsive_response_transform:
                    type: "object"
                    additionalProperties: {type: "number"}
                    description: "largest relative difference, by aerodynamic representation"
                  lu_resolvent:
                    type: "object"
                    additionalProperties: {type: "number"}
                    description: "largest relative difference, by aerodynamic representation"
                  agrees: {type: "boolean"}
              frequency_hz:
                type: "array"
                items: {type: "number"}
              input_psd:
                type: "array"
                items: {type: "number"}
              frequency_response:
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: "object"
                    required: ["magnitude", "phase_deg"]
                    properties:
                      magnitude: {$ref: "#/components/schemas/Definitions_number_array"}
                      phase_deg: {$ref: "#/components/schemas/Definitions_number_array"}
              psd:
                type: "object"
                additionalProperties:
                  type: "object"
                  additionalProperties:
                    type: "array"
                    items: {type: "number"}
              stability: {$ref: "#/components/schemas/Definitions_stability"}
              reason:
                type: "string"
                description: "why the band's statistics are null (an unstable band)"
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        descriptions: {$ref: "#/components/schemas/Definitions_descriptions"}
    Wind:
      title: "wind profile"
      description: "A horizontal wind component against altitude (docs/physics/winds.md): a catalog name (GET /v1/winds), a table, u/v components or speed and direction with a heading (units m/ft, m/s/kt/ft/s), CSV text or a radiosonde-style table, a synthetic builder or the seeded spectral model. Tables are linearly interpolated; altitudes must increase strictly with no gap wider than max_gap_m. Values are checked again by the parser, which reports the offending element's JSON pointer (or the line and column of text)."
      oneOf:
        - {$ref: "#/components/schemas/Wind_catalog_name"}
        - {$ref: "#/components/schemas/Wind_table"}
        - {$ref: "#/components/schemas/Wind_components"}
        - {$ref: "#/components/schemas/Wind_speed_direction"}
        - {$ref: "#/components/schemas/Wind_csv"}
        - {$ref: "#/components/schemas/Wind_sounding"}
        - {$ref: "#/components/schemas/Wind_builder"}
        - {$ref: "#/components/schemas/Wind_model"}
    Wind_catalog_name:
      description: "A built-in profile, e.g. profile-1-like or profile-2-like."
      type: "string"
      minLength: 1
    Wind_numbers:
      type: "array"
      items: {type: "number"}
      minItems: 2
    Wind_altitudes:
      description: "Altitudes, each -1000..1e6 (metres or the altitude_unit's feet: wind profiles are measured from below sea level, e.g. the Dead Sea's -430 m, to 30-50 km; beyond 1,000 km there is no air)."
      type: "array"
      items: {type: "number", minimum: -1000, maximum: 1000000}
      minItems: 2
    Wind_winds:
      description: "Wind speeds or components, each -1000..1000 (m/s or the speed_unit's: jet streams peak near 100 m/s, 200 kt)."
      type: "array"
      items: {type: "number", minimum: -1000, maximum: 1000}
      minItems: 2
    Wind_altitude:
      description: "An altitude, m; -1000..1e6 m (below sea level to where there is no air)."
      type: "number"
      minimum: -1000
      maximum: 1000000
    Wind_wind_speed:
      description: "A wind speed, m/s; -1000..1000 m/s (jet streams peak near 100 m/s)."
      type: "number"
      minimum: -1000
      maximum: 1000
    Wind_length:
      description: "A length along the altitude, m; 0.1..1e6 m (design gusts are 30-300 m long, jet streams thousands of metres thick)."
      type: "number"
      minimum: 0.1
      maximum: 1000000
    Wind_grid_step_m:
      description: "Spacing of the generated grid, m; 0.01..1e5 m (the catalog's is 25 m; at most 2,000,000 points, checked by the generator)."
      type: "number"
      minimum: 0.01
      maximum: 100000
      default: 25
    Wind_component:
      description: "Name of the tabulated component (CR-326 uses the West-East component, W-E)."
      type: "string"
      minLength: 1
      default: "W-E"
    Wind_max_gap_m:
      description: "Largest allowed altitude step between neighbouring points, m; 0.001..1e6 m."
      type: "number"
      minimum: 0.001
      maximum: 1000000
      default: 500
    Wind_table:
      description: "One component against altitude: wind_mps (m/s) or wind with speed_unit; altitude_m or altitude with altitude_unit (a unit is never assumed)."
      type: "object"
      additionalProperties: false
      allOf:
        - {$ref: "#/components/schemas/Wind_one_altitude"}
        - oneOf:
            - required: ["wind_mps"]
              properties:
                wind_mps: {}
            - required: ["wind"]
              properties:
                wind: {}
        - if:
            required: ["altitude"]
            properties:
              altitude: {}
          then:
            required: ["altitude_unit"]
            properties:
              altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        - if:
            required: ["wind"]
            properties:
              wind: {}
          then:
            required: ["speed_unit"]
            properties:
              speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        altitude_m: {$ref: "#/components/schemas/Wind_altitudes"}
        altitude:
          $ref: "#/components/schemas/Wind_altitudes"
          description: "Altitudes in altitude_unit (instead of altitude_m)."
        altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        wind_mps: {$ref: "#/components/schemas/Wind_winds"}
        wind: {$ref: "#/components/schemas/Wind_winds"}
        speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
        component: {$ref: "#/components/schemas/Wind_component"}
        max_gap_m: {$ref: "#/components/schemas/Wind_max_gap_m"}
    Wind_components:
      description: "East (u) and north (v) components of the air's velocity; the profile is w = u sin(h) + v cos(h), the component toward azimuth h = heading_deg (from north toward east; 90 gives W-E). u_mps/v_mps in m/s, or u/v with speed_unit (required with them)."
      type: "object"
      required: ["heading_deg"]
      additionalProperties: false
      allOf:
        - {$ref: "#/components/schemas/Wind_one_altitude"}
        - oneOf:
            - required: ["u_mps", "v_mps"]
              properties:
                u_mps: {}
                v_mps: {}
            - required: ["u", "v"]
              properties:
                u: {}
                v: {}
        - if:
            required: ["altitude"]
            properties:
              altitude: {}
          then:
            required: ["altitude_unit"]
            properties:
              altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        - if:
            required: ["u"]
            properties:
              u: {}
          then:
            required: ["speed_unit"]
            properties:
              speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
        - if:
            required: ["v"]
            properties:
              v: {}
          then:
            required: ["speed_unit"]
            properties:
              speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        altitude_m: {$ref: "#/components/schemas/Wind_altitudes"}
        altitude:
          $ref: "#/components/schemas/Wind_altitudes"
          description: "Altitudes in altitude_unit (instead of altitude_m)."
        altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        u_mps: {$ref: "#/components/schemas/Wind_winds"}
        v_mps: {$ref: "#/components/schemas/Wind_winds"}
        u: {$ref: "#/components/schemas/Wind_winds"}
        v: {$ref: "#/components/schemas/Wind_winds"}
        speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
        heading_deg: {$ref: "#/components/schemas/Wind_heading_deg"}
        max_gap_m: {$ref: "#/components/schemas/Wind_max_gap_m"}
    Wind_csv:
      description: "CSV text with a header naming the columns (docs/physics/winds.md, Measured winds): an altitude column (altitude_m, altitude_ft) and speed + direction (speed_mps/speed_kt/speed_fts, direction_deg; needs heading_deg), u + v (u_mps, v_mps, ...; needs heading_deg) or one component (wind_mps, wind_kt, wind_fts); other columns are ignored; blank lines and lines starting with # are skipped. Unitless names (height, speed) take altitude_unit / speed_unit. Errors name the line and column."
      type: "object"
      required: ["csv"]
      additionalProperties: false
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        csv: {type: "string", minLength: 1}
        component: {$ref: "#/components/schemas/Wind_component"}
        max_gap_m: {$ref: "#/components/schemas/Wind_max_gap_m"}
        heading_deg: {$ref: "#/components/schemas/Wind_heading_deg"}
        altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
    Wind_builder:
      description: "A synthetic design wind on the grid from_m..to_m every step_m."
      type: "object"
      required: ["builder", "from_m", "to_m", "start_altitude_m"]
      properties:
        builder:
          enum: ["sinusoidal", "one_minus_cosine", "quasi_square_wave", "step"]
      oneOf:
        - description: "steady + amplitude sin(2 pi (h - h0)/wavelength) over `cycles` wavelengths from h0, steady elsewhere."
          required: ["builder", "amplitude_mps", "wavelength_m"]
          additionalProperties: false
          properties:
            name: {type: "string"}
            description: {type: "string"}
            source: {type: "string"}
            builder: {const: "sinusoidal"}
            steady_mps:
              allOf:
                - {$ref: "#/components/schemas/Wind_wind_speed"}
                - {default: 0}
            amplitude_mps: {$ref: "#/components/schemas/Wind_wind_speed"}
            wavelength_m: {$ref: "#/components/schemas/Wind_length"}
            start_altitude_m: {$ref: "#/components/schemas/Wind_altitude"}
            cycles:
              allOf:
                - {type: "integer", minimum: 1, maximum: 1000000}
                - {default: 1}
            from_m: {$ref: "#/components/schemas/Wind_altitude"}
            to_m: {$ref: "#/components/schemas/Wind_altitude"}
            step_m: {$ref: "#/components/schemas/Wind_grid_step_m"}
        - description: "peak/2 (1 - cos(2 pi (h - h0)/length)) over one length from h0, 0 elsewhere."
          required: ["builder", "peak_mps", "length_m"]
          additionalProperties: false
          properties:
            name: {type: "string"}
            description: {type: "string"}
            source: {type: "string"}
            builder: {const: "one_minus_cosine"}
            peak_mps: {$ref: "#/components/schemas/Wind_wind_speed"}
            length_m: {$ref: "#/components/schemas/Wind_length"}
            start_altitude_m: {$ref: "#/components/schemas/Wind_altitude"}
            from_m: {$ref: "#/components/schemas/Wind_altitude"}
            to_m: {$ref: "#/components/schemas/Wind_altitude"}
            step_m: {$ref: "#/components/schemas/Wind_grid_step_m"}
        - description: "Quasi-square wave: +amplitude, -amplitude on the halves of each of `cycles` wavelengths, every edge a half-cosine ramp over ramp_fraction of a half wavelength. Design values 9 m/s and 60-300 m."
          required: ["builder", "wavelength_m"]
          additionalProperties: false
          properties:
            name: {type: "string"}
            description: {type: "string"}
            source: {type: "string"}
            builder: {const: "quasi_square_wave"}
            amplitude_mps:
              allOf:
                - {$ref: "#/components/schemas/Wind_wind_speed"}
                - {default: 9}
            wavelength_m: {$ref: "#/components/schemas/Wind_length"}
            start_altitude_m: {$ref: "#/components/schemas/Wind_altitude"}
            cycles:
              allOf:
                - {type: "integer", minimum: 1, maximum: 1000000}
                - {default: 1}
            ramp_fraction:
              allOf:
                - {type: "number", exclusiveMinimum: 0, maximum: 1}
                - {default: 0.1}
            from_m: {$ref: "#/components/schemas/Wind_altitude"}
            to_m: {$ref: "#/components/schemas/Wind_altitude"}
            step_m: {$ref: "#/components/schemas/Wind_grid_step_m"}
        - description: "0 below start_altitude_m, magnitude_mps at and above it."
          required: ["builder", "magnitude_mps"]
          additionalProperties: false
          properties:
            name: {type: "string"}
            description: {type: "string"}
            source: {type: "string"}
            builder: {const: "step"}
            magnitude_mps: {$ref: "#/components/schemas/Wind_wind_speed"}
            start_altitude_m: {$ref: "#/components/schemas/Wind_altitude"}
            from_m: {$ref: "#/components/schemas/Wind_altitude"}
            to_m: {$ref: "#/components/schemas/Wind_altitude"}
            step_m: {$ref: "#/components/schemas/Wind_grid_step_m"}
    Wind_model:
      description: "The seeded spectral model of the catalog profiles: a jet-stream mean plus random-phase structure with a k^-3 / k^-5/3 vertical-wavenumber spectrum (docs/physics/winds.md)."
      type: "object"
      required: ["model"]
      additionalProperties: false
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        model:
          type: "object"
          anyOf:
            - required: ["base"]
            - required: ["seed", "from_m", "to_m", "peak_mps", "peak_altitude_m"]
          additionalProperties: false
          properties:
            base:
              type: "string"
              description: "A catalog wind whose model parameters (or generator model, e.g. eastern-range-detailed) are used for every field not given here."
            seed: {type: "integer", minimum: 0}
            component: {$ref: "#/components/schemas/Wind_component"}
            from_m: {$ref: "#/components/schemas/Wind_altitude"}
            to_m: {$ref: "#/components/schemas/Wind_altitude"}
            step_m: {$ref: "#/components/schemas/Wind_grid_step_m"}
            peak_mps: {$ref: "#/components/schemas/Wind_wind_speed"}
            peak_altitude_m: {$ref: "#/components/schemas/Wind_altitude"}
            background_mps:
              allOf:
                - {$ref: "#/components/schemas/Wind_wind_speed"}
                - {default: 0}
            width_below_m:
              allOf:
                - {$ref: "#/components/schemas/Wind_length"}
                - {default: 4000}
            width_above_m:
              allOf:
                - {$ref: "#/components/schemas/Wind_length"}
                - {default: 2500}
            rms_mps:
              description: "rms of the random structure, m/s; 1e-6..100 m/s (the catalog profiles have 1.5-3 m/s)."
              allOf:
                - {type: "number", minimum: 1e-06, maximum: 100}
                - {default: 2.5}
            longest_wavelength_m:
              allOf:
                - {$ref: "#/components/schemas/Wind_length"}
                - {default: 5000}
            transition_wavelength_m:
              allOf:
                - {$ref: "#/components/schemas/Wind_length"}
                - {default: 150}
            shortest_wavelength_m:
              allOf:
                - {$ref: "#/components/schemas/Wind_length"}
                - {default: 60}
            components:
              allOf:
                - {type: "integer", minimum: 1, maximum: 100000}
                - {default: 300}
            max_realization_shift_m:
              description: "Largest shift of a realization along the altitude, m; 0..1e12 m (the memory it takes is estimated at submission and refused beyond the job memory limit)."
              allOf:
                - {type: "number", minimum: 0, maximum: 1000000000000}
                - {default: 20000}
            structure_exponent:
              type: "number"
              minimum: 0
              exclusiveMaximum: 1
              description: "p > 0: one power-law spectrum E(k) ~ k^-(1+2p) across the band, whose rms wind change over a layer dh grows as dh^p (Fichtl 1972: 0.7; docs/physics/wind-shear-calibration.md). Requires shear_rms_mps."
            shear_rms_mps:
              type: "number"
              minimum: 1e-06
              maximum: 100
              description: "1e-6..100 m/s. The structure's amplitude as the ensemble rms wind change over shear_interval_m (instead of rms_mps). Required with structure_exponent: no published value is built in."
            shear_interval_m:
              description: "The layer thickness shear_rms_mps refers to, m; 0.1..1e6 m."
              allOf:
                - {type: "number", minimum: 0.1, maximum: 1000000}
                - {default: 1000}
    Wind_altitude_unit:
      description: "Unit of `altitude` (and of a text's unitless altitude column): metres or international feet (0.3048 m). Required with `altitude`: there is no default."
      enum: ["m", "metre", "metres", "meter", "meters", "gpm", "ft", "foot", "feet"]
    Wind_speed_unit:
      description: "Unit of the speeds given without _mps (and of a text's unitless speed columns): m/s, knots (1852/3600 m/s), ft/s or km/h. Required with `wind`, `u`/`v` and `speed`: there is no default."
      enum:
        - "m/s"
        - "mps"
        - "ms-1"
        - "m s-1"
        - "kt"
        - "kts"
        - "knot"
        - "knots"
        - "ft/s"
        - "fts"
        - "fps"
        - "km/h"
        - "kmh"
        - "kph"
    Wind_heading_deg:
      description: "Azimuth of the analysis plane's +z axis, degrees from north toward east (90: the W-E component); -360..360."
      type: "number"
      minimum: -360
      maximum: 360
    Wind_one_altitude:
      oneOf:
        - required: ["altitude_m"]
          properties:
            altitude_m: {}
        - required: ["altitude"]
          properties:
            altitude: {}
    Wind_speed_direction:
      description: "Speed (with speed_unit) and direction in the meteorological convention: direction_deg is the azimuth the wind blows FROM (270: a west wind, moving the air toward the east). The profile is the component toward heading_deg, w = -speed cos(direction_deg - heading_deg)."
      type: "object"
      required: ["speed", "direction_deg", "heading_deg"]
      additionalProperties: false
      allOf:
        - {$ref: "#/components/schemas/Wind_one_altitude"}
        - if:
            required: ["altitude"]
            properties:
              altitude: {}
          then:
            required: ["altitude_unit"]
            properties:
              altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        - if:
            required: ["speed"]
            properties:
              speed: {}
          then:
            required: ["speed_unit"]
            properties:
              speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        altitude_m: {$ref: "#/components/schemas/Wind_altitudes"}
        altitude:
          $ref: "#/components/schemas/Wind_altitudes"
          description: "Altitudes in altitude_unit (instead of altitude_m)."
        altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        speed:
          allOf:
            - {$ref: "#/components/schemas/Wind_numbers"}
          description: "Wind speeds, each 0..1000 (in speed_unit)."
          items: {type: "number", minimum: 0, maximum: 1000}
        speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
        direction_deg:
          allOf:
            - {$ref: "#/components/schemas/Wind_numbers"}
          items: {type: "number", minimum: 0, maximum: 360}
        heading_deg: {$ref: "#/components/schemas/Wind_heading_deg"}
        max_gap_m: {$ref: "#/components/schemas/Wind_max_gap_m"}
    Wind_sounding:
      description: "A radiosonde-style whitespace table (e.g. a University of Wyoming TEXT:LIST listing): lines above the header naming a height column are skipped, as are rulers (----) and # comments; a units row may follow the header (hPa m C ... deg knot); fields missing from a fixed-width row are placed by column; levels without height or wind (-9999, //, blanks) are skipped. Columns as for csv, plus the radiosonde names HGHT, DRCT, SKNT (knots), SPED (m/s). Units must be stated by the names, the units row or altitude_unit / speed_unit."
      type: "object"
      required: ["sounding"]
      additionalProperties: false
      properties:
        name: {type: "string"}
        description: {type: "string"}
        source: {type: "string"}
        sounding: {type: "string", minLength: 1}
        component: {$ref: "#/components/schemas/Wind_component"}
        max_gap_m: {$ref: "#/components/schemas/Wind_max_gap_m"}
        heading_deg: {$ref: "#/components/schemas/Wind_heading_deg"}
        altitude_unit: {$ref: "#/components/schemas/Wind_altitude_unit"}
        speed_unit: {$ref: "#/components/schemas/Wind_speed_unit"}
    WindEnsembleJob:
      title: "wind_ensemble job"
      description: "The wind_response analysis (paired envelope statistics and ratios, CR-326 §IV, Tables III-IV) over an ensemble of wind profiles (CR-326 §VI, recommendation 3): per-profile summaries in profile order, percentiles of the maxima with distribution-free confidence bounds and the distribution of each ratio with a seeded bootstrap interval of its mean (docs/physics/ensembles.md). With \"dynamics\": \"trajectory\" every profile is flown through the trajectory flight_time_s instead (as trajectory_response) and the result adds the design-load envelope: percentiles with confidence bounds of each flight's largest |bending moment| at every named station and of every other load indicator asked (docs/physics/trajectory.md)."
      type: "object"
      required: ["kind", "vehicle", "winds"]
      additionalProperties: false
      properties:
        kind: {const: "wind_ensemble"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        dynamics:
          description: "\"bands\" (default): every profile through the frozen bands flight_times_s (CR-326's analysis). \"trajectory\": every profile flown through the trajectory flight_time_s with its coefficients interpolated between the bands (or frozen at one, coefficients), as trajectory_response; the result adds the design-load envelope load_envelope (docs/physics/ensembles.md)."
          allOf:
            - enum: ["bands", "trajectory"]
            - {default: "bands"}
        flight_times_s:
          description: "Bands to run (each must exist in the vehicle); required with dynamics \"bands\", refused with \"trajectory\"."
          type: "array"
          items: {type: "number", minimum: 0, maximum: 100000, description: "Range 0..1e5 s."}
          minItems: 1
          maxItems: 20
          uniqueItems: true
        flight_time_s:
          description: "dynamics \"trajectory\" only (required there): the flight, from and to (s), within the vehicle's band times. Every profile must cover the altitudes flown."
          type: "object"
          required: ["from", "to"]
          additionalProperties: false
          properties:
            from: {type: "number", minimum: 0, maximum: 10000}
            to: {type: "number", minimum: 0, maximum: 10000}
        coefficients:
          description: "dynamics \"trajectory\" only: \"interpolated\" (default): every coefficient varies linearly in flight time between the vehicle's bands. {\"frozen_at_s\": T}: every coefficient held at the band of flight time T, the altitude rising at that band's velocity (CR-326's frozen band)."
          allOf:
            - oneOf:
                - {const: "interpolated"}
                - type: "object"
                  required: ["frozen_at_s"]
                  additionalProperties: false
                  properties:
                    frozen_at_s: {type: "number", minimum: 0, maximum: 10000}
            - {default: "interpolated"}
        output_dt_s:
          description: "dynamics \"trajectory\" only: the step at which each flight's histories are sampled for its maxima (s); the integration step is this divided into steps of at most 4 ms."
          allOf:
            - {type: "number", exclusiveMinimum: 0, maximum: 10}
            - {default: 0.05}
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        reference:
          description: "Representation the ratio tables divide by (CR-326 used PWLG)."
          allOf:
            - enum: ["II", "PP", "PWLG"]
            - {default: "PWLG"}
        coordinates:
          description: "Coordinates to analyse (bands: default eta1, eta2, xi1, beta_c; trajectory: these and the bending moment at every named station of the vehicle, which are always enveloped, as is every other load indicator asked)."
          type: "array"
          items:
            type: "string"
            pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
          minItems: 1
          uniqueItems: true
        selection:
          description: "Automatic envelope-extreme selection (docs/physics/extremes.md): a MAX/MIN pair is dropped while its excursion is below max(min_excursion_fraction * median excursion, min_range_fraction * record range). For wind responses min_range_fraction defaults to 0: they ride on a trend that follows the mean wind, so the record's range says little about the swings. The envelope is selected on the reference representation only and each other representation contributes its turning point of the same type at the matching altitude (paired selection)."
          type: "object"
          additionalProperties: false
          properties:
            min_excursion_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0.25}
            min_range_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0}
            min_separation_m:
              allOf:
                - {type: "number", minimum: 0}
                - {default: 0}
            include_record_ends:
              allOf:
                - {type: "boolean"}
                - {default: false}
            match_tolerance_m:
              description: "A representation's match of a reference envelope point lies within this distance (and within the half-way altitudes to the point's neighbours)."
              allOf:
                - {type: "number", minimum: 0}
                - {default: 100}
            min_fit_excursions:
              description: "Fewest excursions for the Gumbel line fit; with fewer the expected maximum is null with a reason."
              allOf:
                - {type: "integer", minimum: 2, maximum: 1000}
                - {default: 3}
            min_reference_swing_fraction:
              description: "A ratio is given only when the reference's value is at least this fraction of the reference's mean excursion (otherwise null with a reason)."
              allOf:
                - {type: "number", minimum: 0, maximum: 100}
                - {default: 0.5}
        winds:
          description: "The profiles: generated by the spectral model, a list of wind specs, or one CSV text holding many profiles keyed by a profile column."
          type: "object"
          oneOf:
            - required: ["generator"]
              additionalProperties: false
              properties:
                generator:
                  type: "object"
                  required: ["count"]
                  additionalProperties: false
                  properties:
                    model:
                      description: "The spectral model: a catalog wind name that has one (default profile-1-like) or its parameters (as the model of a wind spec; its seed is replaced)."
                      oneOf:
                        - {type: "string"}
                        - {type: "object", additionalProperties: true}
                    count: {type: "integer", minimum: 1, maximum: 100000}
                    seed:
                      description: "Profile i has seed seed + i."
                      allOf:
                        - {type: "integer", minimum: 0, maximum: 9007199254740991}
                        - {default: 1}
                    vary:
                      description: "Distributions of the jet's peak speed and altitude and the structure rms, one draw per profile from its own stream."
                      type: "object"
                      additionalProperties: false
                      properties:
                        peak_mps:
                          type: "object"
                          required: ["distribution", "min", "max"]
                          additionalProperties: false
                          properties:
                            distribution:
                              enum: ["uniform", "normal"]
                            min:
                              type: "number"
                              minimum: 0
                              maximum: 300
                              description: "Range 0..300 m/s: jet-stream peaks are below 150 m/s."
                            max:
                              type: "number"
                              minimum: 0
                              maximum: 300
                              description: "Range 0..300 m/s: jet-stream peaks are below 150 m/s."
                            mean:
                              type: "number"
                              minimum: 0
                              maximum: 300
                              description: "Range 0..300 m/s: jet-stream peaks are below 150 m/s."
                            sd:
                              type: "number"
                              maximum: 300
                              exclusiveMinimum: 0
                              description: "At most the range's width."
                          if:
                            properties:
                              distribution: {const: "normal"}
                          then:
                            required: ["mean", "sd"]
                            properties:
                              mean: {}
                              sd: {}
                        peak_altitude_m:
                          type: "object"
                          required: ["distribution", "min", "max"]
                          additionalProperties: false
                          properties:
                            distribution:
                              enum: ["uniform", "normal"]
                            min:
                              type: "number"
                              minimum: -1000
                              maximum: 200000
                              description: "Range -1000..200000 m: the atmosphere."
                            max:
                              type: "number"
                              minimum: -1000
                              maximum: 200000
                              description: "Range -1000..200000 m: the atmosphere."
                            mean:
                              type: "number"
                              minimum: -1000
                              maximum: 200000
                              description: "Range -1000..200000 m: the atmosphere."
                            sd:
                              type: "number"
                              maximum: 201000
                              exclusiveMinimum: 0
                              description: "At most the range's width."
                          if:
                            properties:
                              distribution: {const: "normal"}
                          then:
                            required: ["mean", "sd"]
                            properties:
                              mean: {}
                              sd: {}
                        rms_mps:
                          type: "object"
                          required: ["distribution", "min", "max"]
                          additionalProperties: false
                          properties:
                            distribution:
                              enum: ["uniform", "normal"]
                            min:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the structure's rms is a few m/s."
                            max:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the structure's rms is a few m/s."
                            mean:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the structure's rms is a few m/s."
                            sd:
                              type: "number"
                              maximum: 100
                              exclusiveMinimum: 0
                              description: "At most the range's width."
                          if:
                            properties:
                              distribution: {const: "normal"}
                          then:
                            required: ["mean", "sd"]
                            properties:
                              mean: {}
                              sd: {}
                        shear_rms_mps:
                          type: "object"
                          required: ["distribution", "min", "max"]
                          additionalProperties: false
                          properties:
                            distribution:
                              enum: ["uniform", "normal"]
                            min:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the rms wind change over shear_interval_m is a few m/s."
                            max:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the rms wind change over shear_interval_m is a few m/s."
                            mean:
                              type: "number"
                              minimum: 0
                              maximum: 100
                              description: "Range 0..100 m/s: the rms wind change over shear_interval_m is a few m/s."
                            sd:
                              type: "number"
                              maximum: 100
                              exclusiveMinimum: 0
                              description: "At most the range's width."
                          if:
                            properties:
                              distribution: {const: "normal"}
                          then:
                            required: ["mean", "sd"]
                            properties:
                              mean: {}
                              sd: {}
            - required: ["profiles"]
              additionalProperties: false
              properties:
                profiles:
                  type: "array"
                  minItems: 1
                  maxItems: 10000
                  items:
                    description: "a wind spec (schemas/wind.schema.json), checked by the wind parser with its index in the pointer"
            - required: ["csv"]
              additionalProperties: true
              properties:
                csv: {type: "string", minLength: 1}
                component: {type: "string"}
                max_gap_m: {type: "number", exclusiveMinimum: 0}
              description: "One CSV text with many profiles keyed by a profile column (api/inputs/wind_profile_set.hpp: the columns of a single CSV wind plus profile; heading_deg, component, max_gap_m and units as for a CSV wind)."
        percentiles:
          description: "Percentiles of the maxima to report, each with distribution-free confidence bounds."
          allOf:
            - type: "array"
              items:
                type: "number"
                minimum: 0.001
                maximum: 99.999
                description: "Range 0.001..99.999 per cent: closer to 0 or 100 no ensemble of at most 100,000 profiles resolves the percentile."
              minItems: 1
              maxItems: 20
            - default: [50, 95, 99, 99.865]
        confidence:
          allOf:
            - {type: "number", exclusiveMinimum: 0, exclusiveMaximum: 1}
            - {default: 0.95}
        bootstrap:
          type: "object"
          additionalProperties: false
          properties:
            resamples:
              allOf:
                - {type: "integer", minimum: 1, maximum: 100000}
                - {default: 1000}
            seed:
              allOf:
                - {type: "integer", minimum: 0, maximum: 9007199254740991}
                - {default: 1}
        keep_histories:
          description: "Ids of the profiles whose response histories are kept in the result (generator: seed-<n>; list: the spec's name or profile-<index>; CSV: the profile column)."
          type: "array"
          items: {type: "string"}
          maxItems: 20
          uniqueItems: true
      if:
        properties:
          dynamics: {const: "trajectory"}
        required: ["dynamics"]
      then:
        required: ["flight_time_s"]
        properties:
          flight_time_s: {}
      else:
        required: ["flight_times_s"]
        properties:
          flight_times_s: {}
    WindEnsembleResult:
      title: "wind_ensemble result"
      description: "Per-profile summaries (arrays in profile order) and the ensemble's distributions of the maxima and of the ratios, per band, coordinate and representation; a summary table in words; histories of the profiles named in keep_histories."
      type: "object"
      required:
        - "kind"
        - "vehicle"
        - "reference"
        - "representations"
        - "coordinates"
        - "profiles"
        - "settings"
        - "units"
        - "bands"
        - "summary"
        - "histories"
        - "cache"
        - "warnings"
      additionalProperties: false
      properties:
        kind: {const: "wind_ensemble"}
        vehicle: {type: "string"}
        reference:
          enum: ["II", "PP", "PWLG"]
        representations:
          type: "array"
          items:
            enum: ["II", "PP", "PWLG"]
        coordinates:
          type: "array"
          items: {type: "string"}
        profiles:
          type: "object"
          required: ["count", "source", "ids"]
          properties:
            count: {type: "integer"}
            source:
              enum: ["generator", "profiles", "csv"]
            ids:
              type: "array"
              items: {type: "string"}
          additionalProperties: false
        settings:
          type: "object"
          properties:
            confidence: {type: "number"}
            percentiles: {$ref: "#/components/schemas/Definitions_number_array"}
            bootstrap:
              type: "object"
              properties:
                resamples: {type: "integer"}
                seed: {type: "integer"}
        units:
          type: "object"
          additionalProperties: {type: "string"}
        bands:
          type: "array"
          items:
            type: "object"
            required:
              - "flight_time_s"
              - "window_m"
              - "response_increment_m"
              - "velocity_mps"
              - "converged"
              - "coordinates"
              - "stability"
            properties:
              flight_time_s: {type: "number"}
              window_m:
                type: "array"
                items: {type: "number"}
              response_increment_m: {type: "number"}
              velocity_mps: {type: "number"}
              converged: {type: "boolean"}
              window_opens_after_s:
                type: "number"
                description: "the earliest time, over the profiles, from the wind record's start to the window"
              settle_time_s:
                type: "number"
                description: "the impulsive responses (all coordinates but y0) are within 5 % of their peaks after this"
              convergence: {$ref: "#/components/schemas/Definitions_convergence"}
              stability: {$ref: "#/components/schemas/Definitions_stability"}
              coordinates:
                type: "object"
                propertyNames:
                  pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
                additionalProperties:
                  type: "object"
                  propertyNames:
                    enum: ["II", "PP", "PWLG"]
                  additionalProperties:
                    type: "object"
                    required: ["local_average", "observed_max", "expected_max", "matched_points", "maxima"]
                    properties:
                      local_average:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      observed_max:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      observed_abs_max:
                        type: "array"
                        items:
                          type: ["number", "null"]
                        description: "per profile the largest |value| over the window (loads are designed to |y|)"
                      expected_max:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      matched_points:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      average_ratio:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      observed_max_ratio:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      expected_max_ratio:
                        type: "array"
                        items:
                          type: ["number", "null"]
                      maxima:
                        type: "object"
                        properties:
                          observed_max:
                            type: "object"
                            required: ["count", "missing", "percentiles"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              percentiles:
                                type: "array"
                                items:
                                  type: "object"
                                  required: ["percent", "value", "lower", "upper", "coverage"]
                                  properties:
                                    percent: {type: "number"}
                                    value:
                                      type: ["number", "null"]
                                    lower:
                                      type: ["number", "null"]
                                    upper:
                                      type: ["number", "null"]
                                    coverage:
                                      type: ["number", "null"]
                                    lower_rank: {type: "integer"}
                                    upper_rank: {type: "integer"}
                                    reason: {type: "string"}
                                  additionalProperties: false
                            additionalProperties: false
                          expected_max:
                            type: "object"
                            required: ["count", "missing", "percentiles"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              percentiles:
                                type: "array"
                                items:
                                  type: "object"
                                  required: ["percent", "value", "lower", "upper", "coverage"]
                                  properties:
                                    percent: {type: "number"}
                                    value:
                                      type: ["number", "null"]
                                    lower:
                                      type: ["number", "null"]
                                    upper:
                                      type: ["number", "null"]
                                    coverage:
                                      type: ["number", "null"]
                                    lower_rank: {type: "integer"}
                                    upper_rank: {type: "integer"}
                                    reason: {type: "string"}
                                  additionalProperties: false
                            additionalProperties: false
                          observed_abs_max:
                            type: "object"
                            required: ["count", "missing", "percentiles"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              percentiles:
                                type: "array"
                                items:
                                  type: "object"
                                  required: ["percent", "value", "lower", "upper", "coverage"]
                                  properties:
                                    percent: {type: "number"}
                                    value:
                                      type: ["number", "null"]
                                    lower:
                                      type: ["number", "null"]
                                    upper:
                                      type: ["number", "null"]
                                    coverage:
                                      type: ["number", "null"]
                                    lower_rank: {type: "integer"}
                                    upper_rank: {type: "integer"}
                                    reason: {type: "string"}
                                  additionalProperties: false
                            additionalProperties: false
                        required: ["observed_max", "expected_max"]
                        additionalProperties: false
                      ratios:
                        type: "object"
                        properties:
                          average_ratio:
                            type: "object"
                            required: ["count", "missing", "mean", "median", "p05", "p95", "ci"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              mean:
                                type: ["number", "null"]
                              median:
                                type: ["number", "null"]
                              p05:
                                type: ["number", "null"]
                              p95:
                                type: ["number", "null"]
                              min:
                                type: ["number", "null"]
                              max:
                                type: ["number", "null"]
                              ci:
                                type: "array"
                                items:
                                  type: ["number", "null"]
                                minItems: 2
                                maxItems: 2
                              reason: {type: "string"}
                              first_missing_reason: {type: "string"}
                            additionalProperties: false
                          observed_max_ratio:
                            type: "object"
                            required: ["count", "missing", "mean", "median", "p05", "p95", "ci"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              mean:
                                type: ["number", "null"]
                              median:
                                type: ["number", "null"]
                              p05:
                                type: ["number", "null"]
                              p95:
                                type: ["number", "null"]
                              min:
                                type: ["number", "null"]
                              max:
                                type: ["number", "null"]
                              ci:
                                type: "array"
                                items:
                                  type: ["number", "null"]
                                minItems: 2
                                maxItems: 2
                              reason: {type: "string"}
                              first_missing_reason: {type: "string"}
                            additionalProperties: false
                          expected_max_ratio:
                            type: "object"
                            required: ["count", "missing", "mean", "median", "p05", "p95", "ci"]
                            properties:
                              count: {type: "integer"}
                              missing: {type: "integer"}
                              mean:
                                type: ["number", "null"]
                              median:
                                type: ["number", "null"]
                              p05:
                                type: ["number", "null"]
                              p95:
                                type: ["number", "null"]
                              min:
                                type: ["number", "null"]
                              max:
                                type: ["number", "null"]
                              ci:
                                type: "array"
                                items:
                                  type: ["number", "null"]
                                minItems: 2
                                maxItems: 2
                              reason: {type: "string"}
                              first_missing_reason: {type: "string"}
                            additionalProperties: false
                        additionalProperties: false
                    additionalProperties: false
            additionalProperties: false
        summary:
          type: "array"
          items:
            type: "object"
            required:
              - "flight_time_s"
              - "coordinate"
              - "representation"
              - "statistic"
              - "mean_change_percent"
              - "ci_percent"
              - "text"
            properties:
              flight_time_s: {type: "number"}
              coordinate: {type: "string"}
              representation: {type: "string"}
              statistic:
                enum: ["average_ratio", "observed_max_ratio", "expected_max_ratio"]
              mean_change_percent:
                type: ["number", "null"]
              ci_percent:
                type: "array"
                items:
                  type: ["number", "null"]
              text: {type: "string"}
            additionalProperties: false
        histories:
          type: "array"
          items:
            type: "object"
            required: ["id", "bands"]
            properties:
              id: {type: "string"}
              bands:
                type: "array"
                items:
                  type: "object"
                  additionalProperties: true
                  description: "One band's time histories of this profile, as a wind_response band's."
            additionalProperties: false
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        descriptions: {$ref: "#/components/schemas/Definitions_descriptions"}
        dynamics:
          description: "\"bands\" (absent: bands) or \"trajectory\": every profile flown through the trajectory; bands, summary and histories are then empty and trajectory and load_envelope hold the result."
          enum: ["bands", "trajectory"]
        trajectory:
          description: "dynamics \"trajectory\": the flight and, per coordinate and representation, each profile's largest value, largest |value| and its time over the whole flight, in profile order, with their percentiles."
          type: "object"
          required:
            - "flight_time_s"
            - "coefficients"
            - "output_dt_s"
            - "integration"
            - "stability"
            - "coordinates"
          properties:
            flight_time_s:
              type: "object"
              required: ["from", "to"]
              properties:
                from: {type: "number"}
                to: {type: "number"}
            coefficients:
              oneOf:
                - {const: "interpolated"}
                - type: "object"
                  required: ["frozen_at_s"]
                  properties:
                    frozen_at_s: {type: "number"}
            output_dt_s: {type: "number"}
            altitude_m:
              description: "the altitudes flown, first and last"
              type: "array"
              items: {type: "number"}
            integration:
              type: "object"
              required: ["method", "order", "step_s", "steps"]
              properties:
                method: {type: "string"}
                order: {type: "integer"}
                step_s: {type: "number"}
                steps: {type: "integer"}
            band_times_s:
              type: "array"
              items: {type: "number"}
            stability:
              type: "object"
              required: ["bands", "bounded"]
              properties:
                bands:
                  type: "array"
                  items:
                    type: "object"
                    required: ["flight_time_s", "max_real_part_per_s", "stable"]
                    properties:
                      flight_time_s: {type: "number"}
                      max_real_part_per_s: {type: "number"}
                      stable: {type: "boolean"}
                bounded: {type: "boolean"}
            coordinates:
              type: "object"
              additionalProperties:
                type: "object"
                propertyNames:
                  enum: ["II", "PP", "PWLG"]
                additionalProperties:
                  type: "object"
                  required: ["observed_max", "observed_abs_max", "time_s", "maxima"]
                  additionalProperties: false
                  properties:
                    observed_max:
                      type: "array"
                      items:
                        type: ["number", "null"]
                    observed_abs_max:
                      type: "array"
                      items:
                        type: ["number", "null"]
                      description: "per profile the largest |value| over the flight (loads are designed to |y|)"
                    time_s:
                      type: "array"
                      items:
                        type: ["number", "null"]
                      description: "per profile the flight time of the largest |value|"
                    maxima:
                      type: "object"
                      required: ["observed_max", "observed_abs_max"]
                      properties:
                        observed_max:
                          type: "object"
                          required: ["count", "missing", "percentiles"]
                          properties:
                            count: {type: "integer"}
                            missing: {type: "integer"}
                            percentiles:
                              type: "array"
                              items:
                                type: "object"
                                required: ["percent", "value", "lower", "upper", "coverage"]
                                properties:
                                  percent: {type: "number"}
                                  value:
                                    type: ["number", "null"]
                                  lower:
                                    type: ["number", "null"]
                                  upper:
                                    type: ["number", "null"]
                                  coverage:
                                    type: ["number", "null"]
                                  lower_rank: {type: "integer"}
                                  upper_rank: {type: "integer"}
                                  reason: {type: "string"}
                                additionalProperties: false
                          additionalProperties: false
                        observed_abs_max:
                          type: "object"
                          required: ["count", "missing", "percentiles"]
                          properties:
                            count: {type: "integer"}
                            missing: {type: "integer"}
                            percentiles:
                              type: "array"
                              items:
                                type: "object"
                                required: ["percent", "value", "lower", "upper", "coverage"]
                                properties:
                                  percent: {type: "number"}
                                  value:
                                    type: ["number", "null"]
                                  lower:
                                    type: ["number", "null"]
                                  upper:
                                    type: ["number", "null"]
                                  coverage:
                                    type: ["number", "null"]
                                  lower_rank: {type: "integer"}
                                  upper_rank: {type: "integer"}
                                  reason: {type: "string"}
                                additionalProperties: false
                          additionalProperties: false
        load_envelope:
          description: "dynamics \"trajectory\": the design-load envelope along the vehicle, one row per enveloped load indicator (the bending moment at every named station and every other load indicator asked), representation and percentile, at the settings' confidence."
          type: "object"
          required: ["statistic", "coordinates", "confidence", "rows"]
          properties:
            statistic: {const: "observed_abs_max"}
            coordinates:
              type: "array"
              items: {type: "string"}
            confidence: {type: "number"}
            basis: {type: "string"}
            rows:
              type: "array"
              items:
                type: "object"
                required: ["station", "x_m", "representation", "percentile", "value", "ci_low", "ci_high"]
                additionalProperties: false
                properties:
                  station:
                    type: "string"
                    description: "a bending moment's station (the vehicle's name, or metres from the nose as asked); another load indicator by its full name (lateral_acceleration@S, q_alpha)"
                  x_m:
                    type: ["number", "null"]
                    description: "the station's distance from the nose (m); null for an indicator without a station"
                  representation:
                    enum: ["II", "PP", "PWLG"]
                  percentile: {type: "number", description: "per cent"}
                  value:
                    type: ["number", "null"]
                    description: "the sample percentile over the profiles of the flight's largest |y|, in the indicator's unit (N m for a bending moment); null when no profile gave one"
                  ci_low:
                    type: ["number", "null"]
                    description: "lower distribution-free confidence bound of the population percentile; null where the ensemble is too small"
                  ci_high:
                    type: ["number", "null"]
                    description: "upper bound; null where the ensemble is too small (a warning says how many profiles it takes)"
    WindResponseJob:
      title: "wind_response job"
      description: "Responses of the chosen coordinates to a wind profile over each band's altitude window (CR-326 §III.D, Table II; Figs. 25-33), their extreme-excursion statistics (§IV; Figs. 34-35, 42-89) and the ratio tables of the representations (Tables III, IV)."
      type: "object"
      required: ["kind", "vehicle", "flight_times_s", "wind"]
      additionalProperties: false
      properties:
        kind: {const: "wind_response"}
        vehicle: {$ref: "#/components/schemas/Definitions_vehicle"}
        flight_times_s:
          description: "Bands to run (each must exist in the vehicle)."
          type: "array"
          items: {type: "number", minimum: 0, maximum: 100000, description: "Range 0..1e5 s."}
          minItems: 1
          maxItems: 20
          uniqueItems: true
        aero: {$ref: "#/components/schemas/Definitions_aero"}
        wind: {$ref: "#/components/schemas/Wind"}
        coordinates:
          description: "Coordinates to report (default every physical coordinate of the model)."
          type: "array"
          items:
            type: "string"
            pattern: "^(y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
          minItems: 1
          uniqueItems: true
        reference:
          description: "Representation the ratio tables divide by (CR-326 used PWLG)."
          allOf:
            - enum: ["II", "PP", "PWLG"]
            - {default: "PWLG"}
        selection:
          description: "Automatic envelope-extreme selection (docs/physics/extremes.md): a MAX/MIN pair is dropped while its excursion is below max(min_excursion_fraction * median excursion, min_range_fraction * record range). For wind responses min_range_fraction defaults to 0: they ride on a trend that follows the mean wind, so the record's range says little about the swings. The envelope is selected on the reference representation only and each other representation contributes its turning point of the same type at the matching altitude (paired selection)."
          type: "object"
          additionalProperties: false
          properties:
            min_excursion_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0.25}
            min_range_fraction:
              allOf:
                - {type: "number", minimum: 0, exclusiveMaximum: 1}
                - {default: 0}
            min_separation_m:
              allOf:
                - {type: "number", minimum: 0}
                - {default: 0}
            include_record_ends:
              allOf:
                - {type: "boolean"}
                - {default: false}
            match_tolerance_m:
              description: "A representation's match of a reference envelope point lies within this distance (and within the half-way altitudes to the point's neighbours)."
              allOf:
                - {type: "number", minimum: 0}
                - {default: 100}
            min_fit_excursions:
              description: "Fewest excursions for the Gumbel line fit; with fewer the expected maximum is null with a reason."
              allOf:
                - {type: "integer", minimum: 2, maximum: 1000}
                - {default: 3}
            min_reference_swing_fraction:
              description: "A ratio is given only when the reference's value is at least this fraction of the reference's mean excursion (otherwise null with a reason)."
              allOf:
                - {type: "number", minimum: 0, maximum: 100}
                - {default: 0.5}
        include_responses:
          description: "Report the response histories (false: statistics and ratios only)."
          allOf:
            - {type: "boolean"}
            - {default: true}
    WindResponseResult:
      title: "wind_response result"
      description: "Responses to a wind profile over each band's window (CR-326 Figs. 25-33), their extreme-excursion statistics (Figs. 34-35, 42-89) and ratio tables (Tables III, IV)."
      type: "object"
      properties:
        kind: {const: "wind_response"}
        vehicle: {type: "string"}
        wind:
          type: "object"
          properties:
            component: {type: "string"}
            altitude_range_m:
              type: "array"
              items: {type: "number"}
          required: ["component", "altitude_range_m"]
          additionalProperties: false
        units:
          type: "object"
          additionalProperties: {type: "string"}
        bands:
          type: "array"
          items:
            type: "object"
            properties:
              flight_time_s: {type: "number"}
              window_m:
                type: "array"
                items: {type: "number"}
                minItems: 2
                maxItems: 2
              response_increment_m: {type: "number"}
              converged: {type: "boolean"}
              window_opens_after_s: {type: "number"}
              settle_time_s: {type: "number"}
              convergence: {$ref: "#/components/schemas/Definitions_convergence"}
              stability: {$ref: "#/components/schemas/Definitions_stability"}
              velocity_mps: {type: "number"}
              extremes:
                type: "object"
                propertyNames:
                  enum: ["II", "PP", "PWLG"]
                additionalProperties:
                  type: "object"
                  propertyNames:
                    pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
                  additionalProperties: {$ref: "#/components/schemas/Definitions_paired_excursion_statistics"}
              altitude_m:
                type: "array"
                items: {type: "number"}
              responses:
                type: "object"
                propertyNames:
                  enum: ["II", "PP", "PWLG"]
                additionalProperties:
                  type: "object"
                  propertyNames:
                    pattern: "^((y0|phi|eta[1-9][0-9]*|xi[1-9][0-9]*|beta_c|beta_e)(_dot)?|alpha|alpha_sensor|alpha_wind|q_alpha|lateral_displacement@[A-Za-z0-9_.+-]+|lateral_acceleration@[A-Za-z0-9_.+-]+|bending_moment@[A-Za-z0-9_.+-]+)$"
                  additionalProperties:
                    type: "array"
                    items: {type: "number"}
              pairing:
                description: "How the envelope of each coordinate was paired: selected on the reference, matched in the others; points without a match are dropped from every representation."
                type: "object"
                additionalProperties:
                  type: "object"
                  properties:
                    reference:
                      enum: ["II", "PP", "PWLG"]
                    tolerance_m: {type: "number"}
                    reference_candidates: {type: "integer", minimum: 0}
                    matched_points: {type: "integer", minimum: 0}
                    dropped:
                      type: "array"
                      items:
                        type: "object"
                        properties:
                          altitude_m: {type: "number"}
                          value: {type: "number"}
                          type:
                            enum: ["MAX", "MIN"]
                          reason: {type: "string"}
                        required: ["altitude_m", "value", "type", "reason"]
                        additionalProperties: false
                    max_difference:
                      type: "object"
                      additionalProperties: {type: "number"}
                  required:
                    - "reference"
                    - "tolerance_m"
                    - "reference_candidates"
                    - "matched_points"
                    - "dropped"
                    - "max_difference"
                  additionalProperties: false
            required:
              - "flight_time_s"
              - "window_m"
              - "response_increment_m"
              - "converged"
              - "window_opens_after_s"
              - "settle_time_s"
              - "velocity_mps"
              - "extremes"
              - "pairing"
              - "convergence"
              - "stability"
            additionalProperties: false
        ratios: {$ref: "#/components/schemas/Definitions_ratio_table"}
        cache: {$ref: "#/components/schemas/Definitions_cache_usage"}
        warnings: {$ref: "#/components/schemas/Definitions_warnings"}
        descriptions: {$ref: "#/components/schemas/Definitions_descriptions"}
      required: ["kind", "vehicle", "wind", "units", "bands", "ratios", "cache", "warnings"]
      additionalProperties: false
    # --- end of generated schemas ---
