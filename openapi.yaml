openapi: 3.1.0
info:
  title: motionstyle
  version: 0.1.0
  description: |
    Motion style transfer with separate control of style, foot-contact timing and trajectory
    (Tang et al., SIGGRAPH Asia 2024). Motions travel as BVH text inside JSON, or as the same data in JSON arrays; an answer uses the form of its request (proto/motion.schema.json).
    Every error body is proto/error.response.schema.json. Every response carries X-Request-Id
    (the request's, when it sent one). Send bodies as application/json; /transfer and /project
    also take the clip alone as a text/plain (or application/octet-stream) BVH body, with their
    options in the query string, and answer its BVH text.
    When the server has API keys, every route except /healthz, /readyz and GET /metrics needs
    `X-API-Key: KEY` or `Authorization: Bearer KEY`.
    `X-Request-Timeout-Ms` lowers the request's deadline (default 60 s): past it, 504.
    Limits of the connection layer (server flags): a request's headers must arrive within
    --header-timeout-ms (10 s) of its first byte and its body within --body-timeout-ms (60 s)
    of the headers, else 408 and the connection closes; a body over --max-body-mb (64 MiB),
    Content-Length or chunked, gets 413 as soon as the limit is passed; headers over 64 KiB
    get 431. A POST body of another type than the route takes gets 415; a route called with
    the wrong method gets 405 with `Allow`. Requests may be pipelined; each is answered in
    order. Past --max-connections open connections, or with the queue full, 503 with
    Retry-After.
servers:
  - url: http://127.0.0.1:8080
components:
  responses:
    Error:
      description: "400 bad JSON, field, query parameter or header (named in `field`); 401 no or wrong API key; 404 no such route; 405 wrong method (with Allow); 408 headers or body too slow; 413 body too large; 415 body of a type the route does not take; 422 unusable motion (the field, and the BVH line or array entry); 431 headers too large; 503 overloaded or not ready (with Retry-After); 504 deadline passed."
      content:
        application/json:
          schema: {$ref: 'proto/error.response.schema.json'}
    Stylized:
      description: The motion on the input's skeleton and frame rate, with its detected contacts; for a BVH body, the BVH text alone (X-Motion-Frames gives its frame count).
      content:
        application/json:
          schema: {$ref: 'proto/stylized.response.schema.json'}
        text/plain:
          schema: {type: string}
  parameters:
    speed_scale:
      name: speed_scale
      in: query
      description: With a BVH body only. Hip-velocity scale, 0.05 to 4 (default 1).
      schema: {type: number, minimum: 0.05, maximum: 4}
paths:
  /transfer:
    post:
      summary: Restyle a content clip; each factor interpolates content -> target.
      parameters:
        - {name: style, in: query, description: With a BVH body only (then required). A style name (GET /styles)., schema: {type: string}}
        - {name: style_weight, in: query, description: With a BVH body only. 0 to 1 (default 1)., schema: {type: number, minimum: 0, maximum: 1}}
        - {name: contact_weight, in: query, description: With a BVH body only. 0 to 1 (default 0)., schema: {type: number, minimum: 0, maximum: 1}}
        - {name: trajectory_weight, in: query, description: With a BVH body only. 0 to 1 (default 0)., schema: {type: number, minimum: 0, maximum: 1}}
        - {$ref: '#/components/parameters/speed_scale'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/transfer.request.schema.json'}
          text/plain:
            schema: {type: string, description: The content clip as BVH text.}
      responses:
        '200': {$ref: '#/components/responses/Stylized'}
        default: {$ref: '#/components/responses/Error'}
  /interpolate:
    post:
      summary: A sweep of factor values, decoded as one batch.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/interpolate.request.schema.json'}
      responses:
        '200':
          description: One result per step, each with its factors.
          content:
            application/json:
              schema:
                type: object
                required: [results]
                properties:
                  results:
                    type: array
                    items: {$ref: 'proto/stylized.response.schema.json'}
        default: {$ref: '#/components/responses/Error'}
  /edit-contacts:
    post:
      summary: Solve the paper's Eq. 6 for the hip velocity that gives the wanted contacts, then decode it.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/edit_contacts.request.schema.json'}
      responses:
        '200':
          description: The edited motion, what was asked, and how close it came (agreement_before/after = share of foot-frames matching the request; contact_precision/recall on contact changes).
          content:
            application/json:
              schema: {$ref: 'proto/stylized.response.schema.json'}
        default: {$ref: '#/components/responses/Error'}
  /project:
    post:
      summary: Encode and decode through the manifold (clean-up), optionally with scaled or replaced hip velocity.
      parameters:
        - {$ref: '#/components/parameters/speed_scale'}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/project.request.schema.json'}
          text/plain:
            schema: {type: string, description: The motion as BVH text.}
      responses:
        '200': {$ref: '#/components/responses/Stylized'}
        default: {$ref: '#/components/responses/Error'}
  /metrics:
    post:
      summary: Motion quality of a clip (contact precision/recall, foot skating, trajectory error against a reference, style).
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: 'proto/metrics.request.schema.json'}
      responses:
        '200':
          description: contact_precision, contact_recall (against the reference's contacts, else against f_delta of the motion's own hip velocity), foot_skating, trajectory_xz_cm and trajectory_angle (with a reference), style {predicted, scores, matches?}.
          content:
            application/json:
              schema: {type: object, required: [contact_precision, contact_recall, foot_skating, style]}
        default: {$ref: '#/components/responses/Error'}
    get:
      summary: Prometheus metrics (text format 0.0.4).
      responses:
        '200':
          description: motionstyle_requests_total{endpoint,code}, motionstyle_request_duration_seconds, motionstyle_queue_duration_seconds, motionstyle_compute_duration_seconds, motionstyle_batch_size, motionstyle_batch_requests, motionstyle_queue_depth, motionstyle_model_info.
          content:
            text/plain: {schema: {type: string}}
  /healthz:
    get:
      summary: The process is up.
      responses:
        '200': {description: '{"status": "ok"}'}
  /readyz:
    get:
      summary: The models are loaded and warmed up, and the server is not draining.
      responses:
        '200': {description: '{"status": "ready"}'}
        '503': {$ref: '#/components/responses/Error'}
  /models:
    get:
      summary: The loaded networks (steps, data hash, hyper-parameters, training log), style labels, window, batching.
      responses:
        '200': {description: 'models, style_labels, window_frames, fps, max_batch, workers'}
        default: {$ref: '#/components/responses/Error'}
  /styles:
    get:
      summary: 'The named style clips bundled with the model, for {"style": {"name": ...}}.'
      responses:
        '200': {description: 'styles: [{name, seconds}]'}
        default: {$ref: '#/components/responses/Error'}
