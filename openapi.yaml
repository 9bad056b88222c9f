openapi: 3.1.0
info:
  title: motionstyle
  version: 0.1.0
  license:
    name: Code and API under the project's terms; bundled models and samples CC BY-NC 4.0 (non-commercial)
    url: https://creativecommons.org/licenses/by-nc/4.0/
  description: |
    Motion style transfer with separate control of style, foot-contact timing and trajectory
    (Tang et al., SIGGRAPH Asia 2024). Motions travel as BVH text inside JSON, as the same data in JSON arrays,
    or as a glTF 2.0 file in base64 (the animation of a skin, or of an animated node tree without one); an
    answer uses the form, up axis and rig of its request's motion (proto/motion.schema.json). Motion
    options (`up_axis`, `units`, `rig`, `channels`, `loop`, and for glTF `animation`) go in a motion object, in
    the request body for all its motions, or in the query string of a raw body; docs/round-trips.md
    shows the settings for Blender, three.js and glTF tools.
    Every error body is proto/error.response.schema.json. Every response carries X-Request-Id
    (the request's, when it sent one). Send bodies as application/json; /transfer and /project
    also take the clip alone as a raw body, with their options in the query string: BVH text as
    text/plain (or application/octet-stream), answered as BVH text; a GLB as model/gltf-binary or a
    .gltf as model/gltf+json, answered as the same kind of file.
    When the server has API keys, every route except /healthz, /readyz and GET /metrics needs
    `X-API-Key: KEY` or `Authorization: Bearer KEY`.
    `X-Request-Timeout-Ms` lowers the request's deadline (default 60 s): past it, 504.
    Limits of the connection layer (server flags): a request's headers must arrive within
    --header-timeout-ms (10 s) of its first byte (a connection that sends nothing: of its
    opening) and its body within --body-timeout-ms (60 s) of the headers, else 408 and the
    connection closes; a body over --max-body-mb (64 MiB), Content-Length or chunked, gets 413
    as soon as the limit is passed; headers over 64 KiB get 431. Request bodies held at once,
    across all connections, share --max-inflight-mb (default min(1024, 8 x --max-body-mb)):
    each counts at its declared Content-Length from the end of its headers (chunked: as it
    arrives) until it is answered, and a body that would pass the budget gets 503 with
    Retry-After and the connection closes. A POST body of another type than the route takes
    gets 415; a route called with the wrong method gets 405 with `Allow`. Every GET route also
    answers HEAD: the same status and headers, without the body. Requests may be pipelined;
    each is answered in order. Past --max-connections open connections, or with the queue
    full, 503 with Retry-After.
servers:
  - url: http://127.0.0.1:8080
security:
  - ApiKey: []
  - Bearer: []
components:
  securitySchemes:
    ApiKey: {type: apiKey, in: header, name: X-API-Key, description: A key from --api-key-file or MOTIONSTYLE_API_KEYS.}
    Bearer: {type: http, scheme: bearer, description: 'The same key, sent as Authorization: Bearer KEY.'}
  headers:
    X-Request-Id:
      description: The request's own X-Request-Id when it sent a usable one (1-128 visible ASCII characters), else a new one.
      schema: {type: string}
    Retry-After:
      description: Seconds to wait before sending again.
      schema: {type: integer}
    Allow:
      description: The methods the route takes.
      schema: {type: string}
  responses:
    Error:
      description: "Any other error: {\"error\": {\"code\", \"message\", \"field\"?}} (proto/error.response.schema.json)."
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: &error_body
        application/json:
          schema: {$ref: 'proto/error.response.schema.json'}
    BadRequest:
      description: Bad JSON, or a field, query parameter or header that is malformed or out of range (named in `field`).
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    Unauthorised:
      description: No API key, or a wrong one, where the server has keys.
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    ForbiddenOrigin:
      description: A request from a browser page on an origin that --cors-origins does not allow.
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    NotFound:
      description: No such route.
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    MethodNotAllowed:
      description: The route does not take this method; Allow lists those it takes.
      headers:
        X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}
        Allow: {$ref: '#/components/headers/Allow'}
      content: *error_body
    RequestTimeout:
      description: The headers did not arrive within --header-timeout-ms of the first byte (or of the connection opening, when it sent nothing), or the body within --body-timeout-ms after them; the connection closes.
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    TooLarge:
      description: The body is over --max-body-mb (refused as soon as the limit is passed, chunked or not).
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    UnsupportedMediaType:
      description: A body of a type the route does not take (the message lists those it takes).
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    UnusableMotion:
      description: An unusable motion (a BVH error with its line, missing joints by name, a non-finite or huge value named like motion.frames[3][7], too short or too long) or an unknown style name (the message lists the model's styles; field style.name, style.mix[1].name, ...).
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    Unavailable:
      description: Overloaded (the queue is full, there are too many connections, or the body would take the request bodies held at once past --max-inflight-mb, and the connection closes) or not ready; retry after Retry-After.
      headers:
        X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}
        Retry-After: {$ref: '#/components/headers/Retry-After'}
      content: *error_body
    DeadlineExceeded:
      description: The request's deadline (X-Request-Timeout-Ms, or --request-timeout-ms) passed.
      headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
      content: *error_body
    Stylized:
      description: The motion on the input's skeleton, axes and frame rate, with its detected contacts; for a raw body, the file alone (BVH text, or the glTF file with its animation replaced).
      headers:
        X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}
        X-Motion-Frames: {description: 'With a raw body: the frame count of the answer.', schema: {type: integer}}
        X-Motion-Rig: {description: 'With a raw body: the rig preset the clip was read as, or joint_map.', schema: {type: string}}
        X-Motion-Up-Axis: {description: 'With a raw body: the up axis the clip was read as.', schema: {enum: [y, z]}}
      content:
        application/json:
          schema: {$ref: 'proto/stylized.response.schema.json'}
        text/plain:
          schema: {type: string}
        model/gltf-binary:
          schema: {type: string, format: binary}
        model/gltf+json:
          schema: {type: string}
  parameters:
    speed_scale:
      name: speed_scale
      in: query
      description: With a raw body only. Hip-velocity scale, 0.05 to 4 (default 1).
      schema: {type: number, minimum: 0.05, maximum: 4}
    up_axis:
      name: up_axis
      in: query
      description: With a raw body only. Which axis is up in the clip; auto reads it off the body.
      schema: {enum: [auto, y, z], default: auto}
    units:
      name: units
      in: query
      description: With a raw body only. The clip's length unit; auto reads it off the body (a person's straight-leg hip height is 50-130 cm); a name, or a number of centimetres per file unit. A unit that makes the body no plausible person gets 422.
      schema: {oneOf: [{enum: [auto, cm, m, mm, dm, in, ft, cmu]}, {type: number, exclusiveMinimum: 0}], default: auto}
    rig:
      name: rig
      in: query
      description: With a raw body only. The clip's joint naming scheme; auto tries each.
      schema: {enum: [auto, bandai-namco, mixamo, cmu, unreal, rigify, blender], default: auto}
    channels:
      name: channels
      in: query
      description: With a raw BVH body only. The answer's channel layout; rotations for three.js BVHLoader.
      schema: {enum: [input, rotations], default: input}
    loop:
      name: loop
      in: query
      description: With a raw body only. Whether the clip is restyled as a loop (auto when its last pose meets its first and it is shorter than the model's 2 s window; the answer has its length and still loops).
      schema: {enum: [auto, "true", "false"], default: auto}
    animation:
      name: animation
      in: query
      description: With a raw glTF body only. Which of the file's animations to restyle, by name or index (a number no animation is named is an index); default the first that moves the rig. One the file lacks gets 422 naming those it has.
      schema: {type: string, minLength: 1}
    X-Request-Id:
      name: X-Request-Id
      in: header
      description: Your id for this request (1-128 visible ASCII characters), echoed and logged.
      schema: {type: string, maxLength: 128}
    X-Request-Timeout-Ms:
      name: X-Request-Timeout-Ms
      in: header
      description: Lowers the request's deadline (default --request-timeout-ms, 60 s); past it, 504.
      schema: {type: integer, minimum: 1}
paths:
  /transfer:
    post:
      operationId: transfer
      summary: Restyle a content clip; each factor interpolates content -> target.
      parameters:
        - {name: style, in: query, description: 'With a raw body only (then required). A style name (GET /styles), or a mix of them with weights, NAME:WEIGHT,NAME:WEIGHT (style=elderly:0.6,feminine:0.4; proto/style_mix.schema.json). A malformed entry is 400 naming it (style.mix[1].weight).', schema: {type: string}}
        - {name: style_weight, in: query, description: With a raw body only. 0 to 1 (default 1)., schema: {type: number, minimum: 0, maximum: 1}}
        - {name: contact_weight, in: query, description: With a raw body only. 0 to 1 (default 0)., schema: {type: number, minimum: 0, maximum: 1}}
        - {name: trajectory_weight, in: query, description: With a raw body only. 0 to 1 (default 0)., schema: {type: number, minimum: 0, maximum: 1}}
        - {$ref: '#/components/parameters/speed_scale'}
        - {$ref: '#/components/parameters/up_axis'}
        - {$ref: '#/components/parameters/units'}
        - {$ref: '#/components/parameters/loop'}
        - {$ref: '#/components/parameters/rig'}
        - {$ref: '#/components/parameters/channels'}
        - {$ref: '#/components/parameters/animation'}
        - {$ref: '#/components/parameters/X-Request-Id'}
        - {$ref: '#/components/parameters/X-Request-Timeout-Ms'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/transfer.request.schema.json'}
            examples:
              200-json-arrays: {externalValue: 'proto/examples/transfer.200.json-arrays.json'}
              200-named-style: {externalValue: 'proto/examples/transfer.200.named-style.json'}
              200-style-and-timing-from-a-clip: {externalValue: 'proto/examples/transfer.200.style-and-timing-from-a-clip.json'}
              200-style-mix: {externalValue: 'proto/examples/transfer.200.style-mix.json'}
              200-style-mix-with-a-clip: {externalValue: 'proto/examples/transfer.200.style-mix-with-a-clip.json'}
              400-factor-out-of-range: {externalValue: 'proto/examples/transfer.400.factor-out-of-range.json'}
              400-unknown-field: {externalValue: 'proto/examples/transfer.400.unknown-field.json'}
              400-style-mix-negative-weight: {externalValue: 'proto/examples/transfer.400.style-mix-negative-weight.json'}
              422-broken-bvh: {externalValue: 'proto/examples/transfer.422.broken-bvh.json'}
              422-unknown-style: {externalValue: 'proto/examples/transfer.422.unknown-style.json'}
          text/plain:
            schema: {type: string, description: The content clip as BVH text.}
          model/gltf-binary:
            schema: {type: string, format: binary, description: The content clip as a GLB file.}
          model/gltf+json:
            schema: {type: string, description: The content clip as a .gltf file with embedded buffers.}
      responses:
        '200': {$ref: '#/components/responses/Stylized'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '404': {$ref: '#/components/responses/NotFound'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/UnusableMotion'}
        '503': {$ref: '#/components/responses/Unavailable'}
        '504': {$ref: '#/components/responses/DeadlineExceeded'}
        default: {$ref: '#/components/responses/Error'}
  /interpolate:
    post:
      operationId: interpolate
      summary: A sweep of factor values, decoded as one batch.
      parameters:
        - {$ref: '#/components/parameters/X-Request-Id'}
        - {$ref: '#/components/parameters/X-Request-Timeout-Ms'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/interpolate.request.schema.json'}
            examples:
              200-style-sweep: {externalValue: 'proto/examples/interpolate.200.style-sweep.json'}
              200-style-mix-sweep: {externalValue: 'proto/examples/interpolate.200.style-mix-sweep.json'}
      responses:
        '200':
          description: One result per step, each with its factors.
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json:
              schema:
                type: object
                required: [results]
                properties:
                  results:
                    type: array
                    items: {$ref: 'proto/stylized.response.schema.json'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '404': {$ref: '#/components/responses/NotFound'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/UnusableMotion'}
        '503': {$ref: '#/components/responses/Unavailable'}
        '504': {$ref: '#/components/responses/DeadlineExceeded'}
        default: {$ref: '#/components/responses/Error'}
  /edit-contacts:
    post:
      operationId: editContacts
      summary: Solve the paper's Eq. 6 for the hip velocity that gives the wanted contacts, then decode it.
      parameters:
        - {$ref: '#/components/parameters/X-Request-Id'}
        - {$ref: '#/components/parameters/X-Request-Timeout-Ms'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/edit_contacts.request.schema.json'}
            examples:
              200-footstep: {externalValue: 'proto/examples/edit-contacts.200.footstep.json'}
              200-swap-legs: {externalValue: 'proto/examples/edit-contacts.200.swap-legs.json'}
              400-both-contacts-and-footsteps: {externalValue: 'proto/examples/edit-contacts.400.both-contacts-and-footsteps.json'}
      responses:
        '200':
          description: The edited motion, what was asked, and how close it came (agreement_before/after = share of foot-frames matching the request; contact_precision/recall on contact changes).
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json:
              schema: {$ref: 'proto/stylized.response.schema.json'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '404': {$ref: '#/components/responses/NotFound'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/UnusableMotion'}
        '503': {$ref: '#/components/responses/Unavailable'}
        '504': {$ref: '#/components/responses/DeadlineExceeded'}
        default: {$ref: '#/components/responses/Error'}
  /project:
    post:
      operationId: project
      summary: Encode and decode through the manifold (clean-up), optionally with scaled or replaced hip velocity.
      parameters:
        - {$ref: '#/components/parameters/speed_scale'}
        - {$ref: '#/components/parameters/up_axis'}
        - {$ref: '#/components/parameters/units'}
        - {$ref: '#/components/parameters/loop'}
        - {$ref: '#/components/parameters/rig'}
        - {$ref: '#/components/parameters/channels'}
        - {$ref: '#/components/parameters/animation'}
        - {$ref: '#/components/parameters/X-Request-Id'}
        - {$ref: '#/components/parameters/X-Request-Timeout-Ms'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/project.request.schema.json'}
            examples:
              200-faster: {externalValue: 'proto/examples/project.200.faster.json'}
              200-hip-from-another-clip: {externalValue: 'proto/examples/project.200.hip-from-another-clip.json'}
              422-json-arrays-short-row: {externalValue: 'proto/examples/project.422.json-arrays-short-row.json'}
          text/plain:
            schema: {type: string, description: The motion as BVH text.}
          model/gltf-binary:
            schema: {type: string, format: binary, description: The motion as a GLB file.}
          model/gltf+json:
            schema: {type: string, description: The motion as a .gltf file with embedded buffers.}
      responses:
        '200': {$ref: '#/components/responses/Stylized'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '404': {$ref: '#/components/responses/NotFound'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/UnusableMotion'}
        '503': {$ref: '#/components/responses/Unavailable'}
        '504': {$ref: '#/components/responses/DeadlineExceeded'}
        default: {$ref: '#/components/responses/Error'}
  /metrics:
    post:
      operationId: measureMotion
      summary: Motion quality of a clip (contact precision/recall, foot skating, trajectory error against a reference, style).
      parameters:
        - {$ref: '#/components/parameters/X-Request-Id'}
        - {$ref: '#/components/parameters/X-Request-Timeout-Ms'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/metrics.request.schema.json'}
            examples:
              200-against-a-reference: {externalValue: 'proto/examples/metrics.200.against-a-reference.json'}
      responses:
        '200':
          description: contact_precision, contact_recall (against the reference's contacts, else against f_delta of the motion's own hip velocity), foot_skating, trajectory_xz_cm and trajectory_angle (with a reference), style {predicted, scores, matches?}, and for plots contacts (per frame, [left, right]) and hip_velocity (per frame at 30 fps, [x left, y up, z forward] in cm/frame). Contacts are read at the clip's own frame rate. A game loop shorter than the 1 s other clips need (0.5 s or longer, its last pose meeting its first, unless its loop is false) is measured with its cycle played over, as /transfer restyles it; measured_as_loop {cycles, cycle_frames} says so, and contacts and hip_velocity are then one cycle's, on the clip's own frames.
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json:
              schema: {type: object, required: [contact_precision, contact_recall, foot_skating, style, contacts, hip_velocity]}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '404': {$ref: '#/components/responses/NotFound'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '408': {$ref: '#/components/responses/RequestTimeout'}
        '413': {$ref: '#/components/responses/TooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '422': {$ref: '#/components/responses/UnusableMotion'}
        '503': {$ref: '#/components/responses/Unavailable'}
        '504': {$ref: '#/components/responses/DeadlineExceeded'}
        default: {$ref: '#/components/responses/Error'}
    get:
      operationId: prometheusMetrics
      summary: Prometheus metrics (text format 0.0.4).
      security: []
      responses:
        '200':
          description: motionstyle_requests_total{endpoint,code}, motionstyle_request_duration_seconds, motionstyle_queue_duration_seconds, motionstyle_compute_duration_seconds, motionstyle_batch_size, motionstyle_batch_requests, motionstyle_queue_depth, motionstyle_model_info.
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            text/plain: {schema: {type: string}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        default: {$ref: '#/components/responses/Error'}
  /healthz:
    get:
      operationId: health
      summary: The process is up.
      security: []
      responses:
        '200':
          description: '{"status": "ok"}'
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        default: {$ref: '#/components/responses/Error'}
  /readyz:
    get:
      operationId: readiness
      summary: The models are loaded and warmed up, and the server is not draining.
      security: []
      responses:
        '200':
          description: '{"status": "ready"}'
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
        '503': {$ref: '#/components/responses/Unavailable'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        default: {$ref: '#/components/responses/Error'}
  /version:
    get:
      operationId: version
      summary: The build (version, git revision) and each model's tag, training steps and data hash.
      security: []
      responses:
        '200':
          description: '{"version", "git_revision", "models": [{"tag", "steps", "data_hash"}]}'
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json:
              schema:
                type: object
                required: [version, git_revision, models]
                properties:
                  version: {type: string}
                  git_revision: {type: string}
                  models:
                    type: array
                    items:
                      type: object
                      required: [tag, steps, data_hash]
                      properties: {tag: {type: string}, steps: {type: integer}, data_hash: {type: string}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        default: {$ref: '#/components/responses/Error'}
  /openapi.yaml:
    get:
      operationId: contract
      summary: This contract.
      security: []
      responses:
        '200':
          description: openapi.yaml as built into the server.
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/yaml: {schema: {type: string}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        default: {$ref: '#/components/responses/Error'}
  /models:
    get:
      operationId: models
      summary: The loaded networks (steps, data hash, hyper-parameters, training log), style labels, window, batching.
      responses:
        '200':
          description: 'models, style_labels, window_frames, fps, max_batch, workers'
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json: {schema: {type: object, required: [models, style_labels]}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '503': {$ref: '#/components/responses/Unavailable'}
        default: {$ref: '#/components/responses/Error'}
  /styles:
    get:
      operationId: styles
      summary: 'The named style clips bundled with the model, for {"style": {"name": ...}}.'
      responses:
        '200':
          description: 'styles: [{name, seconds, learnt}]. learnt: whether the networks were trained on the style; the others are styles by example (bundled clips of several motions; each answer is fitted toward the one whose motion is most like that of the content, as a style clip is: slower, about 1.5 s more per 3 s of content on one core). seconds: the length of its walk.'
          headers: {X-Request-Id: {$ref: '#/components/headers/X-Request-Id'}}
          content:
            application/json: {schema: {type: object, required: [styles]}}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorised'}
        '403': {$ref: '#/components/responses/ForbiddenOrigin'}
        '405': {$ref: '#/components/responses/MethodNotAllowed'}
        '503': {$ref: '#/components/responses/Unavailable'}
        default: {$ref: '#/components/responses/Error'}
