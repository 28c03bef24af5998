// Contract test: the real milstol-server against openapi.yaml.
//
//   MILSTOL_SERVER_BINARY=/path/to/milstol-server node --test contract.test.mjs
//   (or ./run.sh test /path/to/milstol-server)
//
// Every response the server sends here is checked against the operation,
// status, headers and body schema that openapi.yaml declares for it (see
// spec.mjs); the tests add what the schema cannot say (the right error slug and
// pointer, the content-hash rule, caching, examples being real output).
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import net from 'node:net';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, describe, test } from 'node:test';

import { seen, startServer } from './server.mjs';
import {
  allExamples,
  deref,
  operations,
  pointerOf,
  repositoryRoot,
  requestSchemaPointer,
  resolvePointer,
  spec,
  specText,
  validateAt,
} from './spec.mjs';

const binary = process.env.MILSTOL_SERVER_BINARY;
if (!binary) throw new Error('set MILSTOL_SERVER_BINARY to the milstol-server binary (run.sh test does)');

const SAMPLE = 'milstol-1973-sample';
const readRepo = (p) => readFileSync(path.join(repositoryRoot, p), 'utf8');
const readJson = (p) => JSON.parse(readRepo(p));
const examples = {
  aircraft: readJson('docs/examples/sample-aircraft.json'),
  takeoff: readJson('docs/examples/sample-takeoff.json'),
  takeoffHistory: readJson('docs/examples/sample-takeoff-history.json'),
  landing: readJson('docs/examples/sample-landing.json'),
  matrix: readJson('docs/examples/sample-matrix.json'),
  conditions: readJson('docs/examples/sample-conditions.json'),
  takeoffWeightLimit: readJson('docs/examples/sample-takeoff-weight-limit.json'),
  landingWeightLimit: readJson('docs/examples/sample-landing-weight-limit.json'),
  charts: readJson('docs/examples/sample-charts.json'),
  told: readJson('docs/examples/sample-told.json'),
  toldWeightLimit: readJson('docs/examples/sample-told-weight-limit.json'),
  deck: readRepo('tests/data/sample-deck.txt'),
};
const clone = (x) => structuredClone(x);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const sha256 = (text) => createHash('sha256').update(text).digest('hex');

// A response example that is real output. The test that takes it compares it
// with a live answer; the coverage test then checks that every response
// example of the document was taken (or is one of notLive).
const liveExamples = new Set();
function liveExample(responsePointer, name, type) {
  const { node, pointer } = deref(resolvePointer(responsePointer), responsePointer);
  type ??= Object.keys(node.content).find((t) => node.content[t].examples?.[name]);
  const at = `${pointer}/content/${type.replace(/\//g, '~1')}/examples/${name}`;
  liveExamples.add(at);
  return deref(resolvePointer(at)).node.value;
}
const opExample = (template, method, status, name, type) =>
  liveExample(pointerOf('paths', template, method, 'responses', String(status)), name, type);
const componentExample = (response, name) => liveExample(`#/components/responses/${response}`, name);

// Numbers equal to 1e-9 relative; everything else exactly.
function assertClose(actual, expected, where = '') {
  if (typeof expected === 'number') {
    assert.equal(typeof actual, 'number', `${where}: ${JSON.stringify(actual)} is not a number`);
    const tolerance = 1e-9 * Math.max(1, Math.abs(expected), Math.abs(actual));
    assert.ok(Math.abs(actual - expected) <= tolerance, `${where}: ${actual} != ${expected}`);
  } else if (Array.isArray(expected)) {
    assert.ok(Array.isArray(actual), `${where}: not an array`);
    assert.equal(actual.length, expected.length, `${where}: length`);
    expected.forEach((e, i) => assertClose(actual[i], e, `${where}/${i}`));
  } else if (expected && typeof expected === 'object') {
    assert.ok(actual && typeof actual === 'object', `${where}: not an object`);
    assert.deepEqual(Object.keys(actual).sort(), Object.keys(expected).sort(), `${where}: keys`);
    for (const k of Object.keys(expected)) assertClose(actual[k], expected[k], `${where}/${k}`);
  } else {
    assert.equal(actual, expected, where);
  }
}

// What the test sends is checked against the request schema too: a valid
// request must be valid there, and an invalid one refused there where JSON
// Schema can say so.
function assertRequestSchema(template, method, body, valid) {
  const pointer = requestSchemaPointer(template, method);
  assert.ok(pointer, `${method} ${template} has no JSON request body schema`);
  const r = validateAt(pointer, body);
  if (valid) assert.ok(r.ok, `the request schema of ${method} ${template} refuses a request the server takes:\n  ${r.errors.join('\n  ')}`);
  else assert.ok(!r.ok, `the request schema of ${method} ${template} takes a request the server refuses: ${JSON.stringify(body).slice(0, 300)}`);
}

function assertProblem(response, status, slug, pointer) {
  assert.equal(response.status, status, `status: ${response.text}`);
  assert.equal(response.headers.get('content-type'), 'application/problem+json');
  assert.equal(response.body.type, `urn:milstol:problem:${slug}`, response.text);
  assert.equal(response.body.status, status);
  if (pointer !== undefined) assert.equal(response.body.pointer, pointer, response.text);
}

// The analyses' routes (each also under /v1/aircraft/{id}) and their sample requests.
const analysisRoutes = [
  ['/v1/takeoff/weight-limit', examples.takeoffWeightLimit],
  ['/v1/landing/weight-limit', examples.landingWeightLimit],
  ['/v1/takeoff/sensitivities', examples.takeoff],
  ['/v1/landing/sensitivities', examples.landing],
  ['/v1/charts', examples.charts],
  ['/v1/told', examples.told],
  ['/v1/told/weight-limit', examples.toldWeightLimit],
];

let main; // default options
let smallBody; // --max-body-bytes 100000
let shed; // --max-in-flight 1
const servers = [];

before(async () => {
  main = await startServer(binary);
  smallBody = await startServer(binary, ['--max-body-bytes', '100000']);
  shed = await startServer(binary, ['--max-in-flight', '1']);
  servers.push(main, smallBody, shed);
});

after(async () => {
  await Promise.all(servers.map((s) => s.stop()));
});

// ------------------------------------------------------------------ document

describe('openapi.yaml', () => {
  test('is OpenAPI 3.1.0 with the JSON Schema 2020-12 dialect', () => {
    assert.equal(spec.openapi, '3.1.0');
    assert.equal(spec.jsonSchemaDialect, 'https://json-schema.org/draft/2020-12/schema');
  });

  test('every example matches its schema', () => {
    const found = allExamples();
    assert.ok(found.length >= 40, `only ${found.length} examples`);
    const bad = found
      .map((e) => ({ e, r: validateAt(e.schema, e.value) }))
      .filter(({ r }) => !r.ok)
      .map(({ e, r }) => `${e.at}:\n    ${r.errors.slice(0, 5).join('\n    ')}`);
    assert.deepEqual(bad, []);
  });

  test('every request example is the file its x-source names', () => {
    // On a /v1/aircraft/{id}/... route the body names no aircraft: the example
    // is the file without its aircraft_id. Every file under docs/examples is
    // some operation's example.
    const sources = new Set();
    const without = [];
    for (const { template, method, op } of operations) {
      if (!op.requestBody) continue;
      let count = 0;
      for (const [type, media] of Object.entries(deref(op.requestBody).node.content)) {
        for (const [name, raw] of Object.entries(media.examples ?? {})) {
          const example = deref(raw).node;
          const where = `${method} ${template} ${type} example ${name}`;
          const source = example['x-source'];
          assert.ok(source, `${where} names no x-source`);
          sources.add(source);
          count += 1;
          if (type !== 'application/json') {
            assert.equal(example.value, readRepo(source), where);
            continue;
          }
          const file = readJson(source);
          if (template.startsWith('/v1/aircraft/{id}/')) delete file.aircraft_id;
          assert.deepEqual(example.value, file, where);
        }
      }
      if (!count) without.push(`${method} ${template}`);
    }
    assert.deepEqual(without, [], 'operations whose request body has no example');
    const files = readdirSync(path.join(repositoryRoot, 'docs/examples')).filter((f) => f.endsWith('.json'));
    assert.deepEqual(files.map((f) => `docs/examples/${f}`).filter((f) => !sources.has(f)), []);
    assert.ok(sources.has('tests/data/sample-deck.txt'));
  });

  test('request objects are closed (additionalProperties or unevaluatedProperties: false)', () => {
    // An object is closed when a schema that applies at its place says so: its
    // own additionalProperties or unevaluatedProperties, or those of a schema
    // that composes it (allOf, anyOf, oneOf) at the same place. A property's
    // or an item's value is a place of its own.
    const open = [];
    const visit = (schema, pointer, closedHere, depth = 0) => {
      if (!schema || typeof schema !== 'object' || depth > 30) return;
      if (schema.$ref) return visit(resolvePointer(schema.$ref), schema.$ref, closedHere, depth + 1);
      const closed = closedHere || schema.additionalProperties === false || schema.unevaluatedProperties === false;
      if ((schema.type === 'object' || schema.properties) && !closed) open.push(pointer);
      for (const [k, v] of Object.entries(schema.properties ?? {})) visit(v, `${pointer}/properties/${k}`, false, depth + 1);
      for (const key of ['allOf', 'anyOf', 'oneOf']) (schema[key] ?? []).forEach((s, i) => visit(s, `${pointer}/${key}/${i}`, closed, depth + 1));
      if (schema.items) visit(schema.items, `${pointer}/items`, false, depth + 1);
    };
    let bodies = 0;
    for (const { template, method } of operations) {
      const p = requestSchemaPointer(template, method);
      if (!p) continue;
      bodies += 1;
      visit(resolvePointer(p), p, false);
    }
    assert.ok(bodies >= 7, `${bodies} JSON request bodies`);
    assert.deepEqual([...new Set(open)], []);
  });

  test('every request schema refuses its examples with an unknown field added', () => {
    const taken = [];
    for (const { template, method, op } of operations) {
      const p = requestSchemaPointer(template, method);
      if (!p) continue;
      for (const [name, raw] of Object.entries(deref(op.requestBody).node.content['application/json'].examples ?? {})) {
        const value = deref(raw).node.value;
        assert.ok(validateAt(p, value).ok, `${method} ${template} example ${name}`);
        if (validateAt(p, { ...value, unknown_field: 1 }).ok) taken.push(`${method} ${template} example ${name}`);
      }
    }
    assert.deepEqual(taken, []);
  });

  test('every operation declares its error responses with the Problem schema', () => {
    const missing = [];
    for (const { template, method, op } of operations) {
      for (const [status, raw] of Object.entries(op.responses)) {
        if (Number(status) < 400) continue;
        const { node } = deref(raw);
        const problem = node.content?.['application/problem+json'];
        const isReadyzDraining = template === '/readyz' && status === '503';
        if (!problem && !isReadyzDraining) missing.push(`${method} ${template} ${status}`);
      }
      if (!op.responses['500']) missing.push(`${method} ${template} 500`);
    }
    assert.deepEqual(missing, []);
  });
});

// ------------------------------------------------------------------ operations

describe('operations', () => {
  test('GET /healthz', async () => {
    const r = await main.request('GET', '/healthz');
    assert.equal(r.status, 200);
    assert.deepEqual(r.body, opExample('/healthz', 'get', 200, 'ok'));
  });

  test('X-Request-Id is echoed when valid, made when not, and logged', async () => {
    const mine = 'contract-test.1_A';
    const echoed = await main.request('GET', '/healthz', { headers: { 'X-Request-Id': mine } });
    assert.equal(echoed.headers.get('x-request-id'), mine);
    const replaced = await main.request('GET', '/healthz', { headers: { 'X-Request-Id': 'not valid!' } });
    assert.match(replaced.headers.get('x-request-id'), /^[0-9a-f]{16}$/);
    const made = await main.request('GET', '/readyz');
    assert.match(made.headers.get('x-request-id'), /^[0-9a-f]{16}$/);
    let line;
    for (let i = 0; i < 100 && !line; ++i) {
      line = main.log.find((l) => l.event === 'request' && l.request_id === mine);
      if (!line) await sleep(10);
    }
    assert.ok(line, 'no log line carries the request id');
    assert.equal(line.path, '/healthz');
    assert.equal(line.status, 200);
  });

  test('GET /readyz', async () => {
    const r = await main.request('GET', '/readyz');
    assert.equal(r.status, 200);
    assert.deepEqual(r.body, opExample('/readyz', 'get', 200, 'ready'));
  });

  test('GET /metrics is Prometheus text', async () => {
    const r = await main.request('GET', '/metrics');
    assert.equal(r.status, 200);
    assert.match(r.headers.get('content-type'), /^text\/plain; ?version=0\.0\.4/);
    for (const name of [
      'milstol_http_requests_total',
      'milstol_http_request_duration_seconds_bucket',
      'milstol_http_requests_in_flight',
      'milstol_aircraft_cache_hits_total',
      'milstol_result_cache_bytes',
      'milstol_solves_total',
    ])
      assert.ok(r.text.includes(name), `no ${name}`);
    for (const line of r.text.split('\n').filter((l) => l && !l.startsWith('#')))
      assert.match(line, /^[a-z_]+(\{[^}]*\})? [-+0-9.eE]+$|^[a-z_]+(\{[^}]*\})? \+Inf$/, line);
  });

  test('GET /openapi.yaml serves this document', async () => {
    const r = await main.request('GET', '/openapi.yaml');
    assert.equal(r.status, 200);
    assert.equal(r.text, specText, 'the binary embeds another openapi.yaml: rebuild it');
  });

  test('GET / serves the web page (or 404 when built without one), GET /{asset} its files', async () => {
    const r = await main.request('GET', '/');
    assert.ok([200, 404].includes(r.status), `got ${r.status}: ${r.text}`);
    if (r.status === 200) {
      const assets = [...r.text.matchAll(/(?:src|href)="\/([A-Za-z0-9._-]+)"/g)].map((m) => m[1]).filter((a) => a !== 'openapi.yaml');
      for (const asset of new Set(assets)) {
        const a = await main.request('GET', `/${asset}`);
        assert.equal(a.status, 200, `/${asset}`);
      }
    }
    const missing = await main.request('GET', '/no-such-file.js');
    assertProblem(missing, 404, 'not-found');
  });

  test('a new server: /metrics, POST /v1/aircraft (200, 201) and GET /v1/aircraft as the examples say', async () => {
    const fresh = await startServer(binary);
    servers.push(fresh);
    await fresh.request('GET', '/healthz');
    const metrics = await fresh.request('GET', '/metrics');
    assert.ok(metrics.text.startsWith(opExample('/metrics', 'get', 200, 'excerpt', 'text/plain')), metrics.text.slice(0, 400));
    const known = await fresh.request('POST', '/v1/aircraft', { json: examples.aircraft });
    assert.deepEqual(known.body, opExample('/v1/aircraft', 'post', 200, 'known'));
    const copy = { ...examples.aircraft, name: 'a client copy of the sample' };
    const created = await fresh.request('POST', '/v1/aircraft', { json: copy });
    assert.deepEqual(created.body, opExample('/v1/aircraft', 'post', 201, 'created'));
    const list = await fresh.request('GET', '/v1/aircraft');
    assert.deepEqual(list.body, opExample('/v1/aircraft', 'get', 200, 'after-one-post'));
  });

  test('POST /v1/aircraft: 201 new, 200 known; the id is the hash of the canonical JSON', async () => {
    assertRequestSchema('/v1/aircraft', 'post', examples.aircraft, true);
    // The sample's own definition is known already: the built-in, under its content hash.
    const sample = await main.request('POST', '/v1/aircraft', { json: examples.aircraft });
    assert.equal(sample.status, 200, sample.text);
    assert.equal(sample.body.created, false);
    const copy = { ...examples.aircraft, name: 'a client copy of the sample' };
    const first = await main.request('POST', '/v1/aircraft', { json: copy });
    assert.equal(first.status, 201, first.text);
    const { id } = first.body;
    assert.deepEqual(first.body, { id, created: true, href: `/v1/aircraft/${id}` });
    assert.equal(first.headers.get('location'), `/v1/aircraft/${id}`);
    assert.equal(first.headers.get('etag'), `"${id}"`);

    const again = await main.request('POST', '/v1/aircraft', { json: copy });
    assert.equal(again.status, 200);
    assert.deepEqual(again.body, { id, created: false, href: `/v1/aircraft/${id}` });
    assert.equal(again.headers.get('etag'), `"${id}"`);

    const canonical = await main.request('GET', `/v1/aircraft/${id}`);
    assert.equal(canonical.status, 200);
    assert.equal(sha256(canonical.text).slice(0, 32), id, 'id = first 32 hex digits of SHA-256 of the canonical JSON');
    assert.ok(!/\s/.test(canonical.text.replace(/"[^"]*"/g, '')), 'the canonical JSON has no white space');

    const list = await main.request('GET', '/v1/aircraft');
    assert.equal(list.status, 200);
    assert.ok(list.body.stored.includes(id));
    assert.deepEqual(list.body.builtin.map((b) => b.id), [SAMPLE]);
  });

  test('the id ignores key order, white space, 1 vs 1.0 and omitted defaults; not the name', async () => {
    const { id } = (await main.request('POST', '/v1/aircraft', { json: examples.aircraft })).body;
    const reordered = Object.fromEntries(Object.entries(examples.aircraft).reverse());
    reordered.wing_area_ft2 = 1550; // 1550.0 in the file
    reordered.propulsion = { ...reordered.propulsion, slot_thrust_lb: [], windmill_drag_lb: [] };
    const spaced = JSON.stringify(reordered, null, 7).replace(/\n/g, '\r\n\t');
    const r = await main.request('POST', '/v1/aircraft', { body: spaced, headers: { 'Content-Type': 'application/json' } });
    assert.equal(r.status, 200, r.text);
    assert.equal(r.body.id, id);
    const renamed = await main.request('POST', '/v1/aircraft', { json: { ...examples.aircraft, name: 'another name' } });
    assert.equal(renamed.status, 201);
    assert.notEqual(renamed.body.id, id);
  });

  test('GET /v1/aircraft/{id}: ETag, immutable, If-None-Match gives 304', async () => {
    const r = await main.request('GET', `/v1/aircraft/${SAMPLE}`);
    assert.equal(r.status, 200);
    assert.equal(r.headers.get('etag'), `"${SAMPLE}"`);
    assert.equal(r.headers.get('cache-control'), 'public, max-age=31536000, immutable');
    assertClose(r.body, opExample('/v1/aircraft/{id}', 'get', 200, 'sample'), 'example');
    for (const tag of [`"${SAMPLE}"`, SAMPLE, '*']) {
      const nm = await main.request('GET', `/v1/aircraft/${SAMPLE}`, { headers: { 'If-None-Match': tag } });
      assert.equal(nm.status, 304, `If-None-Match: ${tag}`);
      assert.equal(nm.text, '');
    }
    const stale = await main.request('GET', `/v1/aircraft/${SAMPLE}`, { headers: { 'If-None-Match': '"0123"' } });
    assert.equal(stale.status, 200);
  });

  test('POST /v1/takeoff: the sample case, a cache miss then a hit, as the example says', async () => {
    assertRequestSchema('/v1/takeoff', 'post', examples.takeoff, true);
    const first = await main.request('POST', '/v1/takeoff', { json: examples.takeoff });
    assert.equal(first.status, 200, first.text);
    assert.equal(first.headers.get('x-cache'), 'miss');
    assert.equal(first.body.result.status, 'balanced');
    assert.equal(first.body.result.history, undefined);
    assertClose(first.body, componentExample('TakeoffOk', 'sample'), 'example');
    const second = await main.request('POST', '/v1/takeoff', { json: examples.takeoff });
    assert.equal(second.headers.get('x-cache'), 'hit');
    assert.equal(second.text, first.text);
  });

  test('POST /v1/takeoff with history: columns, segments, rows', async () => {
    assertRequestSchema('/v1/takeoff', 'post', examples.takeoffHistory, true);
    const r = await main.request('POST', '/v1/takeoff', { json: examples.takeoffHistory });
    assert.equal(r.status, 200);
    assertClose(r.body, componentExample('TakeoffOk', 'sample-with-history'), 'example');
    const h = r.body.result.history;
    assert.ok(h.rows.length > 0 && h.rows.every((row) => row[2] === false), 'conditions only');
    const all = { ...examples.takeoffHistory, options: { history: 'all', history_interval_s: 0.5 } };
    assertRequestSchema('/v1/takeoff', 'post', all, true);
    const steps = await main.request('POST', '/v1/takeoff', { json: all });
    assert.equal(steps.status, 200);
    assert.ok(steps.body.result.history.rows.some((row) => row[2] === true), 'integration steps');
    assert.ok(steps.body.result.history.rows.length > h.rows.length);
  });

  test('POST /v1/takeoff with the aircraft inline stores it under its hash', async () => {
    const body = { aircraft: examples.aircraft, conditions: examples.takeoff.conditions, rules: examples.takeoff.rules };
    assertRequestSchema('/v1/takeoff', 'post', body, true);
    const r = await main.request('POST', '/v1/takeoff', { json: body });
    assert.equal(r.status, 200, r.text);
    const posted = await main.request('POST', '/v1/aircraft', { json: examples.aircraft });
    assert.equal(r.body.aircraft_id, posted.body.id);
    assert.equal(r.body.result.status, 'balanced');
  });

  test('POST /v1/landing: the sample case as the example says; rules may be omitted', async () => {
    assertRequestSchema('/v1/landing', 'post', examples.landing, true);
    const r = await main.request('POST', '/v1/landing', { json: examples.landing });
    assert.equal(r.status, 200, r.text);
    assert.equal(r.headers.get('x-cache'), 'miss');
    assert.equal(r.body.result.status, 'ok');
    assertClose(r.body, componentExample('LandingOk', 'sample'), 'example');
    const defaults = { aircraft_id: SAMPLE, conditions: { weight_lb: 120000 } };
    assertRequestSchema('/v1/landing', 'post', defaults, true);
    const d = await main.request('POST', '/v1/landing', { json: defaults });
    assert.equal(d.status, 200);
    assert.equal(d.body.rules.flap_deg, 60);
    assert.deepEqual(d.body.conditions, { atmosphere: { day: 'standard' }, headwind_kt: 0, runway_altitude_ft: 0, weight_lb: 120000 });
  });

  test('a user temperature day, a headwind and an altitude are echoed', async () => {
    const body = {
      aircraft_id: SAMPLE,
      conditions: { weight_lb: 130000, runway_altitude_ft: 1000, headwind_kt: 10, atmosphere: { day: 'temperature', temperature_F: 95 } },
      rules: { vmcg_kt: 65, vmca_kt: 85 },
      options: { history: 'none' },
    };
    assertRequestSchema('/v1/takeoff', 'post', body, true);
    const r = await main.request('POST', '/v1/takeoff', { json: body });
    assert.equal(r.status, 200, r.text);
    assert.deepEqual(r.body.conditions, body.conditions);
  });

  test('POST /v1/performance/matrix: the grid as the example says', async () => {
    assertRequestSchema('/v1/performance/matrix', 'post', examples.matrix, true);
    const r = await main.request('POST', '/v1/performance/matrix', { json: examples.matrix });
    assert.equal(r.status, 200, r.text);
    assert.equal(r.body.count, 2);
    assert.match(r.headers.get('x-cache-hits'), /^[0-9]+$/);
    assertClose(r.body, componentExample('MatrixOk', 'sample'), 'example');
    const grid = {
      aircraft_id: SAMPLE,
      weights_lb: [120000, 130000],
      runway_altitudes_ft: [0, 2500],
      headwinds_kt: [0, 10],
      atmospheres: [{ day: 'standard' }, { day: 'cold' }],
      landing_rules: {},
    };
    assertRequestSchema('/v1/performance/matrix', 'post', grid, true);
    const g = await main.request('POST', '/v1/performance/matrix', { json: grid });
    assert.equal(g.status, 200, g.text);
    assert.equal(g.body.count, 16);
    assert.equal(g.body.cases.length, 16);
    // atmosphere outermost, then headwind, altitude, weight fastest
    assert.deepEqual(g.body.cases.slice(0, 3).map((c) => [c.atmosphere.day, c.headwind_kt, c.runway_altitude_ft, c.weight_lb]), [
      ['standard', 0, 0, 120000],
      ['standard', 0, 0, 130000],
      ['standard', 0, 2500, 120000],
    ]);
    assert.equal(g.body.cases[15].atmosphere.day, 'cold');
    assert.ok(g.body.cases.every((c) => c.landing && !c.takeoff));
  });

  test('POST /v1/aircraft/{id}/takeoff, /landing, /matrix', async () => {
    const { id } = (await main.request('POST', '/v1/aircraft', { json: examples.aircraft })).body;
    assertRequestSchema('/v1/aircraft/{id}/takeoff', 'post', examples.conditions, true);
    const t = await main.request('POST', `/v1/aircraft/${id}/takeoff`, { json: examples.conditions });
    assert.equal(t.status, 200, t.text);
    assert.equal(t.body.aircraft_id, id);
    assertClose(t.body.result, componentExample('TakeoffOk', 'sample').result, 'same aircraft, same result');
    const landing = { aircraft_id: id, conditions: examples.landing.conditions, rules: examples.landing.rules };
    assertRequestSchema('/v1/aircraft/{id}/landing', 'post', landing, true);
    const l = await main.request('POST', `/v1/aircraft/${id}/landing`, { json: landing });
    assert.equal(l.status, 200, l.text);
    assert.equal(l.body.result.status, 'ok');
    const { aircraft_id, ...matrix } = examples.matrix;
    assertRequestSchema('/v1/aircraft/{id}/matrix', 'post', matrix, true);
    const m = await main.request('POST', `/v1/aircraft/${SAMPLE}/matrix`, { json: matrix });
    assert.equal(m.status, 200, m.text);
    assert.equal(m.body.aircraft_id, aircraft_id);
  });

  test('POST /v1/decks: the report sample deck as the example says', async () => {
    const r = await main.request('POST', '/v1/decks', { body: examples.deck, headers: { 'Content-Type': 'text/plain' } });
    assert.equal(r.status, 200, r.text);
    assert.deepEqual(r.body.runs.map((run) => run.kind), ['takeoff', 'landing']);
    assertClose(r.body, opExample('/v1/decks', 'post', 200, 'sample'), 'example');
    for (const run of r.body.runs) {
      const a = await main.request('GET', `/v1/aircraft/${run.aircraft_id}`);
      assert.equal(a.status, 200, `the deck's aircraft ${run.aircraft_id} is stored`);
    }
    const bare = await main.request('POST', '/v1/decks', { body: Buffer.from(examples.deck) }); // no Content-Type
    assert.equal(bare.status, 200, bare.text);
  });
});

// ------------------------------------------------------------------ analyses

describe('analyses', () => {
  for (const [route, body] of analysisRoutes) {
    test(`POST ${route}: the sample as the example says, a miss then a hit, and by id`, async () => {
      assertRequestSchema(route, 'post', body, true);
      const first = await main.request('POST', route, { json: body });
      assert.equal(first.status, 200, first.text);
      assertClose(first.body, opExample(route, 'post', 200, 'sample'), 'example');
      const cache = route === '/v1/charts' ? 'x-cache-hits' : 'x-cache';
      const second = await main.request('POST', route, { json: body });
      assert.equal(second.text, first.text);
      if (route === '/v1/charts') assert.equal(second.headers.get(cache), String(first.body.curves.length));
      else assert.equal(second.headers.get(cache), 'hit');
      const { aircraft_id, ...byIdBody } = body;
      const template = `/v1/aircraft/{id}${route.slice(3)}`;
      assertRequestSchema(template, 'post', byIdBody, true);
      const byId = await main.request('POST', `/v1/aircraft/${SAMPLE}${route.slice(3)}`, { json: byIdBody });
      assert.equal(byId.status, 200, byId.text);
      assert.equal(byId.text, first.text);
    });
  }

  test('the weight limit echoes its defaults; the result is the takeoff at the weight found', async () => {
    const r = await main.request('POST', '/v1/takeoff/weight-limit', { json: examples.takeoffWeightLimit });
    assert.equal(r.body.weight_tolerance_lb, 1);
    assert.deepEqual(r.body.accuracy, { mode: 'faithful' });
    const w = r.body.weight_limit;
    assert.equal(w.status, 'found');
    assert.ok(Math.abs(w.margin_ft) <= 1 && !w.distance_jumps, JSON.stringify(w));
    const at = { ...examples.takeoff, conditions: { ...examples.takeoffWeightLimit.conditions, weight_lb: w.weight_lb } };
    const takeoff = await main.request('POST', '/v1/takeoff', { json: at });
    assert.deepEqual(takeoff.body.result, r.body.result);
    const none = { ...examples.landingWeightLimit, landing_distance_available_ft: 100 };
    assertRequestSchema('/v1/landing/weight-limit', 'post', none, true);
    const n = await main.request('POST', '/v1/landing/weight-limit', { json: none });
    assert.equal(n.status, 200, n.text);
    assert.equal(n.body.weight_limit.status, 'none_fits');
    assert.equal(n.body.weight_limit.weight_lb, null);
    assert.equal(n.body.result, undefined);
    const climb = { ...examples.takeoffWeightLimit, min_climb_rate_fpm: -500, weight_tolerance_lb: 10, options: { history: 'conditions' } };
    assertRequestSchema('/v1/takeoff/weight-limit', 'post', climb, true);
    const c = await main.request('POST', '/v1/takeoff/weight-limit', { json: climb });
    assert.equal(c.status, 200, c.text);
    assert.equal(c.body.min_climb_rate_fpm, -500);
    assert.ok(c.body.result.history.rows.length > 0);
  });

  test('sensitivities take steps and echo them', async () => {
    const body = { ...examples.landing, steps: { weight_lb: 2000, headwind_kt: 1 }, accuracy: { mode: 'faithful' } };
    assertRequestSchema('/v1/landing/sensitivities', 'post', body, true);
    const r = await main.request('POST', '/v1/landing/sensitivities', { json: body });
    assert.equal(r.status, 200, r.text);
    assert.deepEqual(r.body.steps, { weight_lb: 2000, runway_altitude_ft: 500, temperature_F: 5, headwind_kt: 1, runway_slope_percent: 0.5, wind_speed_kt: 2 });
    assert.equal(r.body.sensitivities.weight.step_lb, 2000);
    assert.equal(r.body.sensitivities.headwind.step_kt, 1);
  });

  test('POST /v1/charts as CSV: ?format=csv, Accept: text/csv, ?table=weight-limits, as the examples say', async () => {
    const csv = (name) => opExample('/v1/charts', 'post', 200, name, 'text/csv');
    const crlf = (text) => text.replace(/\n/g, '\r\n');
    const points = await main.request('POST', '/v1/charts?format=csv', { json: examples.charts });
    assert.equal(points.status, 200, points.text);
    assert.equal(points.headers.get('content-type'), 'text/csv; charset=utf-8; header=present');
    assert.equal(points.headers.get('content-disposition'), 'attachment; filename="milstol-chart.csv"');
    assert.equal(points.text, crlf(csv('points')));
    const accepted = await main.request('POST', '/v1/charts', { json: examples.charts, headers: { Accept: 'text/csv' } });
    assert.equal(accepted.text, points.text);
    const limits = await main.request('POST', '/v1/aircraft/milstol-1973-sample/charts?format=csv&table=weight-limits', {
      json: examples.charts,
    });
    assert.equal(limits.status, 200, limits.text);
    assert.equal(limits.text, crlf(csv('weight-limits')));
    const json = await main.request('POST', '/v1/charts?format=json', { json: examples.charts, headers: { Accept: 'text/csv;q=0.5, application/json' } });
    assert.equal(json.headers.get('content-type'), 'application/json');
    assert.equal(json.headers.get('content-disposition'), null);
    const landingOnly = { aircraft_id: SAMPLE, weights_lb: [120000], landing_rules: {}, headwind_kt: 5 };
    assertRequestSchema('/v1/charts', 'post', landingOnly, true);
    const l = await main.request('POST', '/v1/charts', { json: landingOnly });
    assert.equal(l.status, 200, l.text);
    assert.equal(l.body.curves.length, 1);
    assert.equal(l.body.curves[0].points[0].takeoff, undefined);
  });

  test('accuracy: converged is echoed, cached apart from faithful, on every route that solves', async () => {
    const converged = { mode: 'converged', tolerance: 1e-7 };
    for (const [route, body] of [
      ['/v1/takeoff', examples.takeoff],
      ['/v1/landing', examples.landing],
      ['/v1/performance/matrix', examples.matrix],
      ['/v1/aircraft/{id}/takeoff', examples.conditions],
      ...analysisRoutes,
    ]) {
      const json = { ...body, accuracy: converged };
      assertRequestSchema(route, 'post', json, true);
      const r = await main.request('POST', route.replace('{id}', SAMPLE), { json });
      assert.equal(r.status, 200, `${route}: ${r.text}`);
      assert.deepEqual(r.body.accuracy, converged, route);
    }
    const faithful = await main.request('POST', '/v1/takeoff', { json: examples.takeoff });
    const again = await main.request('POST', '/v1/takeoff', { json: { ...examples.takeoff, accuracy: { mode: 'converged' } } });
    assert.deepEqual(again.body.accuracy, { mode: 'converged', tolerance: 1e-8 });
    assert.notEqual(again.body.result.balanced_field_length_ft, faithful.body.result.balanced_field_length_ft);
  });
});

// ------------------------------------------------------------------ errors

const S = { aircraft_id: SAMPLE };
const takeoffWith = (changes) => ({ ...S, conditions: { weight_lb: 135000 }, rules: { vmcg_kt: 65 }, ...changes });
const aircraftWith = (change) => {
  const a = clone(examples.aircraft);
  change(a);
  return a;
};

// schema: true when JSON Schema can say the request is invalid (the request
// schema must then refuse it), false when only the server can (sizes that
// depend on other fields, increasing breakpoints, the path's id). example: the
// response example (response, name) that is this request's answer.
const errorCases = [
  { name: 'malformed JSON', path: '/v1/takeoff', body: '{"aircraft_id": "milstol-1973-sample", "conditions": {', status: 400, slug: 'malformed-json', example: ['BadRequestJson', 'malformed-json'] },
  { name: 'empty body', path: '/v1/takeoff', body: '', status: 400, slug: 'malformed-json' },
  { name: 'nesting deeper than 32', path: '/v1/landing', body: `{"a":${'['.repeat(40)}${']'.repeat(40)}}`, status: 400, slug: 'too-deep', example: ['BadRequestJson', 'too-deep'] },
  { name: 'body not an object', path: '/v1/takeoff', json: [1, 2], status: 422, slug: 'wrong-type', schema: true },
  { name: 'wrong type', path: '/v1/takeoff', json: takeoffWith({ conditions: { weight_lb: '135000' } }), status: 422, slug: 'wrong-type', pointer: '/conditions/weight_lb', schema: true, example: ['UnprocessableJson', 'wrong-type'] },
  { name: 'wrong type in a table', path: '/v1/aircraft', json: aircraftWith((a) => (a.aero_tables.alpha_deg[2] = 'four')), status: 422, slug: 'wrong-type', pointer: '/aero_tables/alpha_deg/2', schema: true },
  { name: 'missing field', path: '/v1/takeoff', json: takeoffWith({ conditions: { runway_altitude_ft: 2500 } }), status: 422, slug: 'invalid-field', pointer: '/conditions/weight_lb', schema: true, example: ['UnprocessableJson', 'missing-field'] },
  { name: 'missing takeoff rules', path: '/v1/takeoff', json: { ...S, conditions: { weight_lb: 135000 } }, status: 422, slug: 'invalid-field', pointer: '/rules', schema: true },
  { name: 'missing vmcg_kt', path: '/v1/takeoff', json: takeoffWith({ rules: { vmca_kt: 85 } }), status: 422, slug: 'invalid-field', pointer: '/rules/vmcg_kt', schema: true },
  { name: 'missing aircraft', path: '/v1/takeoff', json: { conditions: { weight_lb: 135000 }, rules: { vmcg_kt: 65 } }, status: 422, slug: 'invalid-field', pointer: '/aircraft', schema: true },
  { name: 'aircraft and aircraft_id', path: '/v1/landing', json: { ...S, aircraft: examples.aircraft, conditions: { weight_lb: 135000 } }, status: 422, slug: 'invalid-field', pointer: '/aircraft_id', schema: true },
  { name: 'missing aircraft field', path: '/v1/aircraft', json: aircraftWith((a) => delete a.wing_area_ft2), status: 422, slug: 'invalid-field', pointer: '/wing_area_ft2', schema: true },
  { name: 'out of range: weight', path: '/v1/takeoff', json: takeoffWith({ conditions: { weight_lb: -5 } }), status: 422, slug: 'invalid-field', pointer: '/conditions/weight_lb', schema: true },
  { name: 'out of range: altitude', path: '/v1/landing', json: { ...S, conditions: { weight_lb: 135000, runway_altitude_ft: 60000 } }, status: 422, slug: 'invalid-field', pointer: '/conditions/runway_altitude_ft', schema: true, example: ['UnprocessableJson', 'out-of-range'] },
  { name: 'out of range: glide slope', path: '/v1/landing', json: { ...S, conditions: { weight_lb: 135000 }, rules: { glide_slope_deg: 3 } }, status: 422, slug: 'invalid-field', pointer: '/rules/glide_slope_deg', schema: true },
  { name: 'out of range: history interval', path: '/v1/takeoff', json: takeoffWith({ options: { history: 'all', history_interval_s: 500 } }), status: 422, slug: 'invalid-field', pointer: '/options/history_interval_s', schema: true },
  { name: 'out of range: engine count', path: '/v1/aircraft', json: aircraftWith((a) => (a.propulsion.engine_count = 2.5)), status: 422, slug: 'invalid-field', pointer: '/propulsion/engine_count', schema: true },
  { name: 'temperature_F without "day":"temperature"', path: '/v1/takeoff', json: takeoffWith({ conditions: { weight_lb: 135000, atmosphere: { day: 'hot', temperature_F: 100 } } }), status: 422, slug: 'invalid-field', pointer: '/conditions/atmosphere/temperature_F', schema: true },
  { name: 'table size mismatch', path: '/v1/aircraft', json: aircraftWith((a) => a.aero_tables.lift_coefficient.pop()), status: 422, slug: 'invalid-field', pointer: '/aero_tables/lift_coefficient', schema: false, example: ['UnprocessableJson', 'table-size'] },
  { name: 'propulsion table size mismatch', path: '/v1/aircraft', json: aircraftWith((a) => a.propulsion.ram_drag_lb.pop()), status: 422, slug: 'invalid-field', pointer: '/propulsion/ram_drag_lb', schema: false },
  { name: 'non-increasing breakpoints', path: '/v1/aircraft', json: aircraftWith((a) => (a.aero_tables.alpha_deg[3] = 0)), status: 422, slug: 'invalid-field', pointer: '/aero_tables/alpha_deg/3', schema: false, example: ['UnprocessableJson', 'breakpoints'] },
  { name: 'unknown enum: day', path: '/v1/takeoff', json: takeoffWith({ conditions: { weight_lb: 135000, atmosphere: { day: 'warm' } } }), status: 422, slug: 'invalid-field', pointer: '/conditions/atmosphere/day', schema: true, example: ['UnprocessableJson', 'unknown-enum'] },
  { name: 'unknown enum: configuration', path: '/v1/aircraft', json: aircraftWith((a) => (a.configuration = 'tilt_rotor')), status: 422, slug: 'invalid-field', pointer: '/configuration', schema: true },
  { name: 'unknown enum: history', path: '/v1/landing', json: { ...S, conditions: { weight_lb: 135000 }, options: { history: 'some' } }, status: 422, slug: 'invalid-field', pointer: '/options/history', schema: true },
  { name: 'unknown field', path: '/v1/takeoff', json: takeoffWith({ rules: { vmcg_kt: 65, vmcg: 65 } }), status: 422, slug: 'unknown-field', pointer: '/rules/vmcg', schema: true, example: ['UnprocessableJson', 'unknown-field'] },
  { name: 'unknown top-level field', path: '/v1/performance/matrix', json: { ...S, weights_lb: [135000], takeoff_rules: { vmcg_kt: 65 }, weight_lb: 1 }, status: 422, slug: 'unknown-field', pointer: '/weight_lb', schema: true },
  { name: 'unknown aircraft field', path: '/v1/aircraft', json: { ...examples.aircraft, wingarea_ft2: 1550 }, status: 422, slug: 'unknown-field', pointer: '/wingarea_ft2', schema: true },
  { name: 'unknown id', path: '/v1/takeoff', json: takeoffWith({ aircraft_id: '0123456789abcdef0123456789abcdef' }), status: 404, slug: 'unknown-aircraft', pointer: '/aircraft_id', example: ['UnknownAircraft', 'unknown-aircraft'] },
  { name: 'unknown id in the path', path: '/v1/aircraft/0123456789abcdef0123456789abcdef/landing', json: { conditions: { weight_lb: 135000 } }, status: 404, slug: 'unknown-aircraft' },
  { name: 'unknown id in the path (matrix)', path: '/v1/aircraft/0123456789abcdef0123456789abcdef/matrix', json: { weights_lb: [1], takeoff_rules: { vmcg_kt: 65 } }, status: 404, slug: 'unknown-aircraft' },
  { name: 'path id and a different body id', path: `/v1/aircraft/${SAMPLE}/takeoff`, json: takeoffWith({ aircraft_id: 'another' }), status: 422, slug: 'invalid-field', pointer: '/aircraft_id', schema: false },
  { name: 'path id and an inline aircraft', path: `/v1/aircraft/${SAMPLE}/takeoff`, json: { aircraft: examples.aircraft, conditions: { weight_lb: 135000 }, rules: { vmcg_kt: 65 } }, status: 422, slug: 'invalid-field', pointer: '/aircraft', schema: true },
  { name: 'a table over its limit', path: '/v1/aircraft', json: aircraftWith((a) => (a.propulsion.airspeed_kt = Array.from({ length: 300 }, (_, i) => i))), status: 413, slug: 'too-large', pointer: '/propulsion/airspeed_kt', schema: true, example: ['PayloadTooLarge', 'too-large'] },
  { name: 'grid too large', path: '/v1/performance/matrix', json: { ...S, weights_lb: Array.from({ length: 500 }, (_, i) => 100000 + 100 * i), runway_altitudes_ft: [0, 1000, 2000, 3000, 4000], takeoff_rules: { vmcg_kt: 65 } }, status: 422, slug: 'grid-too-large', pointer: '/weights_lb', schema: false, example: ['UnprocessableGrid', 'grid-too-large'] },
  { name: 'no rules for the grid', path: '/v1/performance/matrix', json: { ...S, weights_lb: [135000] }, status: 422, slug: 'invalid-field', pointer: '/takeoff_rules', schema: true },
  { name: 'empty grid axis', path: '/v1/performance/matrix', json: { ...S, weights_lb: [], takeoff_rules: { vmcg_kt: 65 } }, status: 422, slug: 'invalid-field', pointer: '/weights_lb', schema: true },
  { name: 'a grid value out of range', path: '/v1/performance/matrix', json: { ...S, weights_lb: [135000], headwinds_kt: [0, 500], takeoff_rules: { vmcg_kt: 65 } }, status: 422, slug: 'invalid-field', pointer: '/headwinds_kt/1', schema: true },
  { name: 'weight-limit: a weight given', path: '/v1/takeoff/weight-limit', json: { ...examples.takeoffWeightLimit, conditions: { weight_lb: 1 } }, status: 422, slug: 'invalid-field', pointer: '/conditions/weight_lb', schema: true, example: ['UnprocessableJson', 'weight-is-found'] },
  { name: 'weight-limit: no runway length', path: '/v1/aircraft/milstol-1973-sample/takeoff/weight-limit', json: { ...examples.takeoffWeightLimit, runway_length_available_ft: undefined, aircraft_id: undefined }, status: 422, slug: 'invalid-field', pointer: '/runway_length_available_ft', schema: true },
  { name: 'weight-limit: an empty range', path: '/v1/landing/weight-limit', json: { ...examples.landingWeightLimit, max_weight_lb: 100000 }, status: 422, slug: 'invalid-field', pointer: '/max_weight_lb', schema: false },
  { name: 'weight-limit: no climb rate for a landing', path: '/v1/aircraft/milstol-1973-sample/landing/weight-limit', json: { ...examples.landingWeightLimit, aircraft_id: undefined, min_climb_rate_fpm: 100 }, status: 422, slug: 'unknown-field', pointer: '/min_climb_rate_fpm', schema: true },
  { name: 'sensitivities: a step not > 0', path: '/v1/takeoff/sensitivities', json: { ...examples.takeoff, steps: { weight_lb: 0 } }, status: 422, slug: 'invalid-field', pointer: '/steps/weight_lb', schema: true },
  { name: 'sensitivities: no history', path: '/v1/aircraft/milstol-1973-sample/takeoff/sensitivities', json: { ...examples.conditions, options: { history: 'all' } }, status: 422, slug: 'unknown-field', pointer: '/options', schema: true },
  { name: 'sensitivities: a step of the wrong type', path: '/v1/landing/sensitivities', json: { ...examples.landing, steps: { headwind_kt: '2' } }, status: 422, slug: 'wrong-type', pointer: '/steps/headwind_kt', schema: true },
  { name: 'sensitivities: an unknown step', path: '/v1/aircraft/milstol-1973-sample/landing/sensitivities', json: { conditions: examples.landing.conditions, steps: { altitude_ft: 100 } }, status: 422, slug: 'unknown-field', pointer: '/steps/altitude_ft', schema: true },
  { name: 'charts: a distance without its rules', path: '/v1/charts', json: { ...examples.charts, landing_rules: undefined }, status: 422, slug: 'invalid-field', pointer: '/landing_distance_available_ft', schema: true, example: ['UnprocessableGrid', 'needs-rules'] },
  { name: 'charts: a weight range without a distance', path: '/v1/aircraft/milstol-1973-sample/charts', json: { ...examples.charts, aircraft_id: undefined, runway_length_available_ft: undefined, landing_distance_available_ft: undefined }, status: 422, slug: 'invalid-field', pointer: '/min_weight_lb', schema: true },
  { name: 'charts: a headwind axis', path: '/v1/charts', json: { ...examples.charts, headwinds_kt: [0, 10] }, status: 422, slug: 'unknown-field', pointer: '/headwinds_kt', schema: true },
  { name: 'charts: weight limits over the case budget', path: '/v1/charts', json: { ...examples.charts, runway_altitudes_ft: Array.from({ length: 40 }, (_, i) => 100 * i) }, status: 422, slug: 'grid-too-large', pointer: '/weights_lb', schema: false, example: ['UnprocessableGrid', 'chart-too-large'] },
  { name: 'charts: an axis over its limit', path: '/v1/charts', json: { ...examples.charts, weights_lb: Array.from({ length: 1001 }, (_, i) => 100000 + i) }, status: 413, slug: 'too-large', pointer: '/weights_lb', schema: true },
  { name: 'charts: the weight-limits table without a distance', path: '/v1/charts?format=csv&table=weight-limits', json: { aircraft_id: SAMPLE, weights_lb: [120000], takeoff_rules: { vmcg_kt: 65 } }, status: 422, slug: 'invalid-field', pointer: '/runway_length_available_ft', schema: false },
  { name: 'charts: an unknown format', path: '/v1/charts?format=xlsx', json: examples.charts, status: 400, slug: 'invalid-query', example: ['BadRequestCharts', 'invalid-query'] },
  { name: 'told: an unknown format', path: '/v1/told?format=pdf', json: examples.told, status: 400, slug: 'invalid-query', example: ['BadRequestTold', 'invalid-query'] },
  { name: 'told: no declared TORA', path: '/v1/told', json: { ...examples.told, conditions: { ...examples.told.conditions, runway: { slope_percent: 1 } } }, status: 422, slug: 'invalid-field', pointer: '/conditions/runway/distances/takeoff_run_available_ft', schema: true },
  { name: 'told: no runway', path: '/v1/aircraft/milstol-1973-sample/told', json: { ...examples.told, aircraft_id: undefined, conditions: examples.takeoff.conditions }, status: 422, slug: 'invalid-field', pointer: '/conditions/runway/distances/takeoff_run_available_ft', schema: true },
  { name: 'told: the civil rules', path: '/v1/told', json: { ...examples.told, takeoff_rules: { vmcg_kt: 65, standard: 'far-25' } }, status: 422, slug: 'invalid-field', pointer: '/takeoff_rules/standard', schema: false },
  { name: 'told: a landing weight without landing rules', path: '/v1/told', json: { ...examples.told, landing_rules: undefined, landing_weight_lb: 120000 }, status: 422, slug: 'invalid-field', pointer: '/landing_weight_lb', schema: true },
  { name: 'told: no takeoff rules', path: '/v1/told', json: { ...examples.told, takeoff_rules: undefined }, status: 422, slug: 'invalid-field', pointer: '/takeoff_rules', schema: true },
  { name: 'told weight limit: a weight given', path: '/v1/told/weight-limit', json: { ...examples.toldWeightLimit, conditions: { ...examples.toldWeightLimit.conditions, weight_lb: 1 } }, status: 422, slug: 'invalid-field', pointer: '/conditions/weight_lb', schema: true },
  { name: 'told weight limit: landing rules', path: '/v1/told/weight-limit', json: { ...examples.toldWeightLimit, landing_rules: {} }, status: 422, slug: 'invalid-field', pointer: '/landing_rules', schema: true },
  { name: 'charts: an unknown table', path: '/v1/aircraft/milstol-1973-sample/charts?format=csv&table=all', json: { ...examples.charts, aircraft_id: undefined }, status: 400, slug: 'invalid-query' },
  { name: 'accuracy: a tolerance with faithful', path: '/v1/takeoff', json: { ...examples.takeoff, accuracy: { tolerance: 1e-8 } }, status: 422, slug: 'invalid-field', pointer: '/accuracy/tolerance', schema: true },
  { name: 'accuracy: a tolerance out of range', path: '/v1/performance/matrix', json: { ...examples.matrix, accuracy: { mode: 'converged', tolerance: 0.01 } }, status: 422, slug: 'invalid-field', pointer: '/accuracy/tolerance', schema: true },
  { name: 'accuracy: an unknown mode', path: '/v1/landing/weight-limit', json: { ...examples.landingWeightLimit, accuracy: { mode: 'exact' } }, status: 422, slug: 'invalid-field', pointer: '/accuracy/mode', schema: true },
  ...analysisRoutes.flatMap(([route, body]) => {
    const byId = `/v1/aircraft/0123456789abcdef0123456789abcdef${route.slice(3)}`;
    const { aircraft_id, ...byIdBody } = body;
    return [
      { name: `unknown id (${route})`, path: route, json: { ...body, aircraft_id: '0123456789abcdef0123456789abcdef' }, status: 404, slug: 'unknown-aircraft', pointer: '/aircraft_id' },
      { name: `unknown id in the path (${route})`, path: byId, json: byIdBody, status: 404, slug: 'unknown-aircraft' },
      { name: `unknown field (${route})`, path: route, json: { ...body, weight: 1 }, status: 422, slug: 'unknown-field', pointer: '/weight', schema: true },
      { name: `wrong content type (${route})`, path: route, body: JSON.stringify(body), headers: { 'Content-Type': 'text/plain' }, status: 415, slug: 'unsupported-media-type' },
      { name: `wrong content type (${byId})`, path: `/v1/aircraft/${SAMPLE}${route.slice(3)}`, body: JSON.stringify(byIdBody), headers: { 'Content-Type': 'application/xml' }, status: 415, slug: 'unsupported-media-type' },
      { name: `malformed JSON (${route})`, path: route, body: '[1,', status: 400, slug: 'malformed-json' },
      { name: `malformed JSON (${byId})`, path: `/v1/aircraft/${SAMPLE}${route.slice(3)}`, body: '{', status: 400, slug: 'malformed-json' },
    ];
  }),
  { name: 'wrong content type (JSON route)', path: '/v1/takeoff', body: JSON.stringify(takeoffWith({})), headers: { 'Content-Type': 'text/plain' }, status: 415, slug: 'unsupported-media-type', example: ['UnsupportedMediaType', 'unsupported-media-type'] },
  { name: 'wrong content type (deck route)', path: '/v1/decks', body: examples.deck, headers: { 'Content-Type': 'application/json' }, status: 415, slug: 'unsupported-media-type' },
  { name: 'deck syntax', path: '/v1/decks', body: '$MAIN NWT=1, WTL=135000., NHF=1, HFL=2500., IATM=9 $\n', headers: { 'Content-Type': 'text/plain' }, status: 422, slug: 'deck-syntax', line: 1, example: ['UnprocessableDeck', 'deck-syntax'] },
  { name: 'deck physics', path: '/v1/decks', body: examples.deck.replace('WTL=135000.', 'WTL=-5.'), headers: { 'Content-Type': 'text/plain' }, status: 422, slug: 'invalid-field', line: 1, pointer: '/runs/0/weight_lb' },
];

describe('errors', () => {
  for (const c of errorCases) {
    test(`${c.status} ${c.slug}: ${c.name}`, async () => {
      const template = (c.path.startsWith('/v1/aircraft/') ? c.path.replace(/^\/v1\/aircraft\/[^/]+/, '/v1/aircraft/{id}') : c.path).split('?')[0];
      if (c.schema !== undefined) assertRequestSchema(template, 'post', c.json, !c.schema);
      const headers = { ...(c.headers ?? {}) };
      if (c.body !== undefined && !headers['Content-Type']) headers['Content-Type'] = 'application/json';
      const r = await main.request('POST', c.path, { json: c.json, body: c.body, headers });
      assertProblem(r, c.status, c.slug, c.pointer);
      if (c.line !== undefined) assert.equal(r.body.line, c.line);
      if (c.example) assert.deepEqual(r.body, componentExample(...c.example));
    });
  }

  test('404 unknown-aircraft: GET an unknown id', async () => {
    const r = await main.request('GET', '/v1/aircraft/0123456789abcdef0123456789abcdef');
    assertProblem(r, 404, 'unknown-aircraft');
    assert.match(r.body.detail, /POST its definition/);
  });

  test('404 not-found: an unknown route', async () => {
    for (const p of ['/v2/takeoff', '/v1/aircraft/x/y/z', '/v1/takeoff/extra']) {
      const r = await main.request('GET', p);
      assertProblem(r, 404, 'not-found');
      if (p === '/v2/takeoff') assert.deepEqual(r.body, componentExample('NoSuchRoute', 'not-found'));
    }
    const posted = await main.request('POST', '/v1/nothing', { json: {} });
    assertProblem(posted, 404, 'not-found');
  });

  test('405 method-not-allowed with Allow', async () => {
    const cases = [
      ['GET', '/v1/takeoff', 'POST'],
      ['DELETE', '/v1/landing', 'POST'],
      ['DELETE', '/v1/aircraft', 'GET, HEAD, POST'],
      ['POST', `/v1/aircraft/${SAMPLE}`, 'GET, HEAD'],
      ['GET', `/v1/aircraft/${SAMPLE}/matrix`, 'POST'],
      ['POST', '/healthz', 'GET, HEAD'],
      ['PUT', '/v1/decks', 'POST'],
      ['GET', '/v1/takeoff/weight-limit', 'POST'],
      ['DELETE', '/v1/landing/weight-limit', 'POST'],
      ['GET', '/v1/takeoff/sensitivities', 'POST'],
      ['PATCH', '/v1/landing/sensitivities', 'POST'],
      ['GET', '/v1/charts', 'POST'],
      ['GET', `/v1/aircraft/${SAMPLE}/takeoff/weight-limit`, 'POST'],
      ['DELETE', `/v1/aircraft/${SAMPLE}/landing/weight-limit`, 'POST'],
      ['GET', `/v1/aircraft/${SAMPLE}/takeoff/sensitivities`, 'POST'],
      ['GET', `/v1/aircraft/${SAMPLE}/landing/sensitivities`, 'POST'],
      ['PUT', `/v1/aircraft/${SAMPLE}/charts`, 'POST'],
    ];
    for (const [method, p, allow] of cases) {
      const init = ['POST', 'PUT', 'PATCH'].includes(method) ? { json: {} } : {};
      const r = await main.request(method, p, init);
      assertProblem(r, 405, 'method-not-allowed');
      assert.equal(r.headers.get('allow'), allow, `${method} ${p}`);
      if (method === 'GET' && p === '/v1/takeoff') assert.deepEqual(r.body, componentExample('MethodNotAllowed', 'method-not-allowed'));
    }
  });

  test('414 http-414: a URI over 8 KiB', async () => {
    const r = await main.request('GET', `/healthz?pad=${'a'.repeat(9000)}`);
    assertProblem(r, 414, 'http-414');
  });

  test('400 http-400: a header over 8 KiB', async () => {
    const r = await main.request('GET', '/v1/aircraft', { headers: { 'X-Padding': 'a'.repeat(9000) } });
    assertProblem(r, 400, 'http-400');
  });
});

// ------------------------------------------------------------------ field lists

// A schema's properties and required list, through $ref and allOf.
function schemaProperties(pointer) {
  const { node } = deref({ $ref: pointer });
  const properties = { ...(node.properties ?? {}) };
  const required = new Set(node.required ?? []);
  for (const part of node.allOf ?? []) {
    const sub = part.$ref ? schemaProperties(part.$ref) : { properties: part.properties ?? {}, required: new Set(part.required ?? []) };
    Object.assign(properties, sub.properties);
    for (const r of sub.required) required.add(r);
  }
  for (const [k, v] of Object.entries(properties)) properties[k] = v.$ref ? deref(v).node : v;
  return { properties, required };
}

// The server's field list for each object, and the schema that documents it.
const fieldListSchemas = {
  conditions: '#/components/schemas/Conditions',
  atmosphere: '#/components/schemas/Atmosphere',
  takeoff_rules: '#/components/schemas/TakeoffRules',
  landing_rules: '#/components/schemas/LandingRules',
  accuracy: '#/components/schemas/Accuracy',
  aircraft: '#/components/schemas/AircraftDefinition',
  alpha_limits: '#/components/schemas/AlphaLimits',
  coefficient_increment: '#/components/schemas/CoefficientIncrement',
  propulsion: '#/components/schemas/Propulsion',
  surface_friction: '#/components/schemas/SurfaceFriction',
  brakes_and_tires: '#/components/schemas/BrakesAndTires',
  wind_factors: '#/components/schemas/WindFactors',
  v1: '#/components/schemas/V1Selection',
  rotation_speed: '#/components/schemas/RotationSpeed',
  flare: '#/components/schemas/Flare',
  runway: '#/components/schemas/Runway',
  declared_distances: '#/components/schemas/DeclaredDistances',
  surface: '#/components/schemas/Surface',
  wind: '#/components/schemas/Wind',
  field: '#/components/schemas/FieldPressure',
  temperature: '#/components/schemas/Temperature',
};
const RULE_KEYWORDS = ['default', 'minimum', 'exclusiveMinimum', 'maximum', 'exclusiveMaximum', 'multipleOf'];
const baseTypes = (t) => (Array.isArray(t) ? t : [t]).filter((x) => x !== 'null');

describe('field lists', () => {
  let served;
  before(async () => {
    served = (await main.request('GET', '/v1/schema/fields')).body;
  });

  for (const [list, pointer] of Object.entries(fieldListSchemas)) {
    test(`${list}: every listed field is in ${pointer.split('/').pop()} with the same type, default, range and presence, and every number or choice there is listed`, () => {
      const { properties, required } = schemaProperties(pointer);
      const fields = served[list];
      assert.ok(Array.isArray(fields) && fields.length > 0, list);
      for (const f of fields) {
        const p = properties[f.name];
        assert.ok(p, `${list}.${f.name} is served but ${pointer} has no such property`);
        assert.deepEqual(baseTypes(p.type), [f.type], `${list}.${f.name}: type`);
        for (const k of RULE_KEYWORDS) assert.equal(p[k], f[k], `${list}.${f.name}: ${k}`);
        if (f.enum) assert.deepEqual((p.enum ?? []).filter((x) => x !== null), f.enum, `${list}.${f.name}: enum`);
        if (!f.only_with) assert.equal(required.has(f.name), f.required, `${list}.${f.name}: required`);
      }
      const listed = new Set(fields.map((f) => f.name));
      for (const [name, p] of Object.entries(properties)) {
        const scalar = baseTypes(p.type).some((t) => t === 'number' || t === 'integer') || (p.enum && baseTypes(p.type).includes('string'));
        if (scalar) assert.ok(listed.has(name), `${pointer} has ${name}, which the server's ${list} list lacks`);
      }
    });
  }
  test('a range by unit (the altimeter setting, the temperature) is the one the server enforces in that unit', async () => {
    const byUnit = [['field', 'altimeter_setting'], ['temperature', 'value']].map(([list, name]) => [list, name, served[list].find((f) => f.name === name)]);
    for (const [list, name, f] of byUnit) {
      assert.ok(f && f.range_by_unit, `${list}.${name} serves its range by unit`);
      const units = served[list].find((x) => x.name === 'unit').enum;
      assert.deepEqual(Object.keys(f.range_by_unit).sort(), [...units].sort(), `${list}.${name}: a range for every unit`);
      for (const [unit, range] of Object.entries(f.range_by_unit)) {
        for (const [value, ok] of [[range.minimum, true], [range.maximum, true], [range.maximum + 0.5, false], [range.minimum - 0.5, false]]) {
          const conditions = list === 'field'
            ? { weight_lb: 135000, runway_altitude_ft: 0, field: { elevation_ft: 2500, altimeter_setting: value, unit } }
            : { weight_lb: 135000, runway_altitude_ft: 2500, temperature: { value, unit } };
          const r = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions, rules: { vmcg_kt: 65, vmca_kt: 85 } } });
          if (ok) assert.equal(r.status, 200, `${list}.${name} = ${value} ${unit}: ${r.text}`);
          else {
            assert.equal(r.status, 422, `${list}.${name} = ${value} ${unit}: ${r.text}`);
            assert.equal(r.body.pointer, `/conditions/${list}/${name}`);
          }
        }
      }
    }
  });
});

// ------------------------------------------------------------------ rule sets

describe('rule sets', () => {
  const runway = { heading_deg: 270, slope_percent: 0.5, distances: { takeoff_run_available_ft: 3500, stopway_ft: 200, clearway_ft: 300, landing_distance_available_ft: 3000 }, surface: { condition: 'dry' } };
  const conditions = (weight_lb, extra = {}) => ({ weight_lb, runway_altitude_ft: 2500, atmosphere: { day: 'hot' }, runway, wind: { from_deg: 300, speed_kt: 12, gust_kt: 18 }, ...extra });

  test('milstol-1973 on a runway: the 1973 balance with the slope, the wind components and the declared distances reported', async () => {
    const body = { aircraft_id: SAMPLE, conditions: conditions(135000), rules: { vmcg_kt: 65, vmca_kt: 85 } };
    assertRequestSchema('/v1/takeoff', 'post', body, true);
    const r = await main.request('POST', '/v1/takeoff', { json: body });
    assert.equal(r.status, 200, r.text);
    const res = r.body.result;
    assert.equal(res.status, 'balanced');
    assert.equal(res.runway.slope_percent, 0.5);
    assertClose(res.runway.wind.headwind_kt, 12 * Math.cos(Math.PI / 6), 'headwind');
    assertClose(res.runway.wind.crosswind_kt, 12 * Math.sin(Math.PI / 6), 'crosswind');
    assert.equal(res.runway.headwind_used_kt, res.runway.wind.headwind_kt, 'milstol-1973 takes the reported wind');
    assert.equal(res.far25, undefined);
    assert.equal(r.body.rules.standard, undefined, 'the default rule set is not echoed');
  });

  test('far-25 takeoff: the accelerate-stop and takeoff distances by their rules, the wind factored, V1 within its range', async () => {
    const body = { aircraft_id: SAMPLE, conditions: conditions(110000), rules: { vmcg_kt: 65, vmca_kt: 85, standard: 'far-25' } };
    assertRequestSchema('/v1/takeoff', 'post', body, true);
    const r = await main.request('POST', '/v1/takeoff', { json: body });
    assert.equal(r.status, 200, r.text);
    const { far25, runway: rw, engine_out_path, all_engines_path } = r.body.result;
    assert.equal(r.body.rules.standard, 'far-25');
    assertClose(rw.headwind_used_kt, 0.5 * rw.wind.headwind_kt, 'FAR 25.105(d)(1): half the headwind');
    const td = far25.takeoff_distance;
    assert.ok(td.distance_ft >= td.engine_out_ft - 1e-9 && td.distance_ft >= td.all_engines_factored_ft - 1e-9);
    assertClose(td.all_engines_factored_ft, 1.15 * all_engines_path.screen.distance_ft, 'the 1.15 factor');
    assertClose(td.engine_out_ft, engine_out_path.screen.distance_ft, 'the engine-out distance to the screen');
    const asd = far25.accelerate_stop;
    assert.ok(asd.distance_ft >= asd.engine_out_ft - 1e-9 && asd.distance_ft >= asd.all_engines_ft - 1e-9);
    assert.equal(far25.screen_height_ft, 35);
    assert.equal(far25.reverse_thrust_credited, false, 'no reverse thrust credit on a dry runway');
    assert.ok(far25.v1_range.exists && far25.v1_kt >= far25.v1_range.lowest_kt - 1e-9 && far25.v1_kt <= far25.v1_range.highest_kt + 1e-9);
    assert.equal(far25.fits_declared_distances, true);
  });

  test('far-25 landing: from the screen with a flare, the operating factors against LDA', async () => {
    const body = { aircraft_id: SAMPLE, conditions: conditions(135000), rules: { flap_deg: 50, max_sink_rate_fps: 12, standard: 'far-25', flare: { pitch_rate_dps: 2 } } };
    assertRequestSchema('/v1/landing', 'post', body, true);
    const r = await main.request('POST', '/v1/landing', { json: body });
    assert.equal(r.status, 200, r.text);
    const f = r.body.result.far25;
    assert.equal(f.flare, true);
    assertClose(f.operating_factor, 1 / 0.6, 'dry: 1 / 0.6');
    assertClose(f.required_landing_distance_ft, f.dry_landing_distance_ft / 0.6, 'required distance');
    assert.equal(f.landing_distance_available.available_ft, 3000);
    assert.equal(f.landing_distance_available.fits, f.required_landing_distance_ft <= 3000);
    // Wet: 1.15 more.
    const wet = structuredClone(body);
    wet.conditions.runway = { ...runway, surface: { condition: 'wet' } };
    const w = await main.request('POST', '/v1/landing', { json: wet });
    assert.equal(w.status, 200, w.text);
    assertClose(w.body.result.far25.operating_factor, 1.15 / 0.6, 'wet: 1.15 / 0.6');
  });

  test('weight limits on declared distances: far-25 names what binds, and the weight fed back fits every declared distance', async () => {
    const { weight_lb: _w, ...site } = conditions(0);
    const body = { aircraft_id: SAMPLE, conditions: site, rules: { vmcg_kt: 65, vmca_kt: 85, standard: 'far-25' }, min_weight_lb: 80000, max_weight_lb: 160000 };
    assertRequestSchema('/v1/takeoff/weight-limit', 'post', body, true);
    assertRequestSchema('/v1/takeoff/weight-limit', 'post', { ...body, runway_length_available_ft: 3000 }, false);
    const r = await main.request('POST', '/v1/takeoff/weight-limit', { json: body });
    assert.equal(r.status, 200, r.text);
    const w = r.body.weight_limit;
    assert.equal(w.status, 'found');
    assert.equal(r.body.runway_length_available_ft, undefined, 'no distance available is echoed on declared distances');
    assert.equal(w.runway_length_available_ft, null, 'far-25: several distances bind');
    assert.equal(w.margin_ft, null);
    assert.equal(w.binding_limits[0], w.binding_constraint);
    const declared = ['takeoff_run_available', 'takeoff_distance_available', 'accelerate_stop_distance_available', 'climb_gradient'];
    for (const b of w.binding_limits) assert.ok(declared.includes(b), b);
    const fed = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions: { ...site, weight_lb: w.weight_lb }, rules: body.rules } });
    assert.equal(fed.status, 200, fed.text);
    const f = fed.body.result.far25;
    assert.equal(f.fits_declared_distances, true);
    assert.equal(f.second_segment.meets, true);
    const checks = f.declared_distance_checks;
    for (const [limit, check] of Object.entries(checks)) {
      assert.ok(check.required_ft <= check.available_ft + 1e-9, limit);
      if (w.binding_limits.includes(limit)) assert.ok(check.available_ft - check.required_ft <= 1, `${limit} binds within 1 ft`);
    }
    if (w.binding_constraint === 'climb_gradient')
      assert.ok(f.second_segment.gradient_percent - f.second_segment.required_percent < 0.01, 'the gradient binds');
    // The heavier end of the bracket breaks the binding limit.
    const heavier = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions: { ...site, weight_lb: w.next_weight_lb }, rules: body.rules } });
    const h = heavier.body.result.far25;
    assert.ok(!h.fits_declared_distances || !h.second_segment.meets, 'the next weight does not fit');

    // milstol-1973 on the same TORA: the balanced field against TORA.
    const m = { ...body, rules: { vmcg_kt: 65, vmca_kt: 85 } };
    const old = await main.request('POST', '/v1/takeoff/weight-limit', { json: m });
    assert.equal(old.status, 200, old.text);
    assert.equal(old.body.weight_limit.runway_length_available_ft, runway.distances.takeoff_run_available_ft);
    assertClose(old.body.weight_limit.margin_ft, runway.distances.takeoff_run_available_ft - old.body.weight_limit.balanced_field_length_ft, 'margin against TORA');

    // A landing on a runway that declares only a TORA needs its distance available.
    const landing = { aircraft_id: SAMPLE, conditions: { ...site, runway: { heading_deg: 270, distances: { takeoff_run_available_ft: 3500 } } }, min_weight_lb: 80000, max_weight_lb: 160000 };
    assertRequestSchema('/v1/landing/weight-limit', 'post', landing, false);
    const none = await main.request('POST', '/v1/landing/weight-limit', { json: landing });
    assert.equal(none.status, 422, none.text);
    assert.equal(none.body.pointer, '/landing_distance_available_ft');
  });

  test('a matrix and a chart on a runway in a wind: each case as /v1/takeoff solves it, each curve\'s weight limit as the weight-limit route finds it', async () => {
    const rules = { vmcg_kt: 65, vmca_kt: 85, standard: 'far-25' };
    const wind = { from_deg: 300, speed_kt: 12 };
    const matrix = { aircraft_id: SAMPLE, weights_lb: [100000, 110000], runway_altitudes_ft: [2500], atmospheres: [{ day: 'hot' }], runway, wind, takeoff_rules: rules };
    assertRequestSchema('/v1/performance/matrix', 'post', matrix, true);
    assertRequestSchema('/v1/performance/matrix', 'post', { ...matrix, headwinds_kt: [0] }, false);
    const m = await main.request('POST', '/v1/performance/matrix', { json: matrix });
    assert.equal(m.status, 200, m.text);
    for (const { takeoff, ...conditions } of m.body.cases) {
      assert.deepEqual(conditions.runway.distances, { ...runway.distances });
      const one = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions, rules } });
      assert.equal(one.status, 200, one.text);
      assert.deepEqual(takeoff, one.body.result, `the case at ${conditions.weight_lb} lb`);
    }
    const chart = { ...matrix, runway_altitudes_ft: [0, 2500], min_weight_lb: 80000, max_weight_lb: 160000, landing_rules: { flap_deg: 50, max_sink_rate_fps: 12 } };
    assertRequestSchema('/v1/charts', 'post', chart, true);
    assertRequestSchema('/v1/charts', 'post', { ...chart, runway_length_available_ft: 3000 }, false);
    const { min_weight_lb: _a, max_weight_lb: _b, ...noRange } = chart;
    assertRequestSchema('/v1/charts', 'post', noRange, false);
    const c = await main.request('POST', '/v1/charts', { json: chart });
    assert.equal(c.status, 200, c.text);
    assert.deepEqual(c.body.runway.distances, { ...runway.distances });
    assert.equal(c.body.runway_length_available_ft, undefined);
    for (const curve of c.body.curves) {
      const { weights_lb: _w, runway_altitudes_ft: _h, atmospheres: _t, landing_rules: _l, takeoff_rules: _r, ...rest } = chart;
      const site = { runway_altitude_ft: curve.runway_altitude_ft, atmosphere: { day: 'hot' }, runway, wind };
      const w = await main.request('POST', '/v1/takeoff/weight-limit', { json: { aircraft_id: SAMPLE, conditions: site, rules, min_weight_lb: rest.min_weight_lb, max_weight_lb: rest.max_weight_lb } });
      assert.equal(w.status, 200, w.text);
      assert.equal(curve.takeoff_weight_limit.weight_lb, w.body.weight_limit.weight_lb, `the weight limit at ${curve.runway_altitude_ft} ft`);
      assert.deepEqual(curve.takeoff_weight_limit.binding_limits, w.body.weight_limit.binding_limits);
      assert.equal(curve.landing_weight_limit.landing_distance_available_ft, runway.distances.landing_distance_available_ft, 'milstol-1973 landing against LDA');
    }
  });

  test('sensitivities on a runway: the slope, the reported wind in place of the headwind, the surface against dry', async () => {
    const wet = { ...runway, surface: { condition: 'wet' } };
    const body = { aircraft_id: SAMPLE, conditions: conditions(135000, { runway: wet }), rules: { vmcg_kt: 65, vmca_kt: 85 }, steps: { runway_slope_percent: 0.25 } };
    assertRequestSchema('/v1/takeoff/sensitivities', 'post', body, true);
    const r = await main.request('POST', '/v1/takeoff/sensitivities', { json: body });
    assert.equal(r.status, 200, r.text);
    const s = r.body.sensitivities;
    assert.deepEqual(Object.keys(s).sort(), ['runway_altitude', 'runway_slope', 'surface', 'temperature', 'weight', 'wind_speed']);
    assert.equal(r.body.steps.runway_slope_percent, 0.25);
    const field = async (change) => {
      const c = structuredClone(body.conditions);
      change(c);
      const t = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions: c, rules: body.rules } });
      assert.equal(t.status, 200, t.text);
      return t.body.result.balanced_field_length_ft;
    };
    assert.equal(s.runway_slope.step_percent, 0.25);
    if (s.runway_slope.scheme === 'central') {
      const up = await field((c) => (c.runway.slope_percent = 0.75));
      const down = await field((c) => (c.runway.slope_percent = 0.25));
      assertClose(s.runway_slope.ft_per_percent, (up - down) / 0.5, 'the central difference of two takeoffs');
    }
    assert.ok(s.runway_slope.ft_per_percent > 0, 'uphill lengthens it');
    assert.ok(s.wind_speed.ft_per_kt < 0, 'a wind 30 deg off the nose shortens it');
    assert.equal(s.surface.scheme, 'comparison');
    assert.equal(s.surface.step_percent, undefined);
    const dry = await field((c) => (c.runway.surface = { condition: 'dry' }));
    assertClose(s.surface.ft_against_dry, r.body.base.balanced_field_length_ft - dry, 'wet minus dry');
    const bad = await main.request('POST', '/v1/takeoff/sensitivities', { json: { ...body, steps: { wind_speed_kt: 0 } } });
    assert.equal(bad.status, 422, bad.text);
    assert.equal(bad.body.pointer, '/steps/wind_speed_kt');
  });
});

// ------------------------------------------------------------------ TOLD

describe('told', () => {
  const card = async (tora_ft, extra = {}) => {
    const body = structuredClone(examples.told);
    body.conditions.runway.distances.takeoff_run_available_ft = tora_ft;
    Object.assign(body, extra);
    assertRequestSchema('/v1/told', 'post', body, true);
    const r = await main.request('POST', '/v1/told', { json: body });
    assert.equal(r.status, 200, r.text);
    return r.body.card;
  };

  test('the text card: ?format=text and Accept: text/plain answer the example, 72 columns', async () => {
    const text = await main.request('POST', '/v1/told?format=text', { json: examples.told });
    assert.equal(text.status, 200, text.text);
    assert.equal(text.headers.get('content-type'), 'text/plain; charset=utf-8');
    assert.equal(text.text, opExample('/v1/told', 'post', 200, 'sample', 'text/plain'));
    for (const line of text.text.split('\n')) assert.ok(line.length <= 72, `over 72 columns: ${line}`);
    const accepted = await main.request('POST', `/v1/aircraft/${SAMPLE}/told`, {
      json: { ...examples.told, aircraft_id: undefined }, headers: { Accept: 'text/plain' },
    });
    assert.equal(accepted.text, text.text);
    const json = await main.request('POST', '/v1/told', { json: examples.told, headers: { Accept: 'text/plain;q=0.5, application/json' } });
    assert.equal(json.headers.get('content-type'), 'application/json');
    // Each speed printed is the JSON's card figure.
    const c = json.body.card.takeoff;
    assert.match(text.text, new RegExp(`S1 DECISION SPEED +${c.decision.s1.card_kt} KT`));
    assert.match(text.text, new RegExp(`REFUSAL SPEED +${c.refusal.speed.card_kt} KT`));
    assert.match(text.text, new RegExp(`MINIMUM GO SPEED +${c.minimum_go.speed.card_kt} KT`));
  });

  test('2,500 ft and 4,000 ft of runway: VMCG <= S1 <= refusal, the refusal speed rises and the minimum go speed falls with the runway', async () => {
    const short = await card(2500);
    const long = await card(4000);
    for (const c of [short, long]) {
      const t = c.takeoff;
      assert.equal(c.status, 'ok');
      assert.equal(t.decision.status, 'exists');
      assert.ok(t.vmcg.kt <= t.decision.s1.kt + 1e-9 && t.decision.s1.kt <= t.refusal.speed.kt + 1e-9);
      assert.ok(t.decision.s1.kt <= t.rotation_speed.kt + 1e-9);
      assert.ok(t.acceleration_check.speed_kt <= t.decision.s1.card_kt - 10);
      assert.equal(t.acceleration_check.speed_kt % 5, 0);
      assert.ok(t.critical_field_length_check.fits);
    }
    assert.ok(long.takeoff.refusal.speed.kt >= short.takeoff.refusal.speed.kt);
    const go = (c) => (c.takeoff.minimum_go.speed ? c.takeoff.minimum_go.speed.kt : 0);
    assert.ok(go(long) <= go(short));
    assert.equal(short.takeoff.decision.upper_set_by, 'refusal_speed');
    assert.equal(long.takeoff.decision.upper_set_by, 'rotation_speed');
    // The card's critical field length is the 1973 balanced field length.
    const t = await main.request('POST', '/v1/takeoff', { json: examples.takeoff });
    assert.equal(short.takeoff.critical_field_length.ft, t.body.result.balanced_field_length_ft);
    assert.equal(short.landing.total_distance.ft, (await main.request('POST', '/v1/landing', { json: examples.landing })).body.result.total_distance_ft);
  });

  test('a runway shorter than the critical field length: no decision speed, with the shortfall, as a 200', async () => {
    const c = await card(2200);
    assert.equal(c.status, 'no_decision_speed');
    const d = c.takeoff.decision;
    assert.equal(d.status, 'none');
    assert.equal(d.s1, null);
    assert.ok(d.shortfall_kt > 0);
    assertClose(d.shortfall_kt, d.lower.kt - d.upper.kt, 'shortfall');
    assert.equal(c.takeoff.acceleration_check, null);
    assert.equal(c.takeoff.critical_field_length_check.fits, false);
  });

  test('brakes and tires: the brake-energy speed from the aircraft, never lower with a higher limit; a limit below the energy at VMCG leaves no S1', async () => {
    const definition = (await main.request('GET', `/v1/aircraft/${SAMPLE}`)).body;
    const withLimits = async (limit) => {
      const aircraft = { ...definition, brakes_and_tires: { brake_energy_limit_ft_lb: limit, braked_wheels: 8, tire_speed_limit_kt: 120 } };
      assertRequestSchema('/v1/aircraft', 'post', aircraft, true);
      const stored = await main.request('POST', '/v1/aircraft', { json: aircraft });
      assert.ok([200, 201].includes(stored.status), stored.text);
      assert.deepEqual(stored.body.definition?.brakes_and_tires ?? (await main.request('GET', `/v1/aircraft/${stored.body.id}`)).body.brakes_and_tires,
        { brake_energy_limit_ft_lb: limit, braked_wheels: 8, tire_speed_limit_kt: 120 });
      const { aircraft_id, ...body } = examples.told;
      const r = await main.request('POST', `/v1/aircraft/${stored.body.id}/told`, { json: body });
      assert.equal(r.status, 200, r.text);
      return r.body.card;
    };
    const low = await withLimits(2.0e6);
    const high = await withLimits(3.0e6);
    assert.equal(low.takeoff.brake_energy.status, 'found');
    assert.ok(high.takeoff.brake_energy.speed.kt >= low.takeoff.brake_energy.speed.kt);
    assert.ok(low.takeoff.tire_speed.within);
    const vmcg_energy = low.takeoff.brake_energy.energy_at_vmcg_per_brake_ft_lb;
    const none = await withLimits(Math.floor(0.9 * vmcg_energy));
    assert.notEqual(none.takeoff.decision.status, 'exists');
    assert.equal(none.takeoff.decision.upper_set_by, 'brake_energy_speed');
    const bad = await main.request('POST', '/v1/aircraft', { json: { ...definition, brakes_and_tires: { brake_energy_limit_ft_lb: 2e6 } } });
    assert.equal(bad.status, 422, bad.text);
  });

  test('the weight limit: the card at the weight found has an S1 whose bounds meet, the next weight has none', async () => {
    const r = await main.request('POST', '/v1/told/weight-limit', { json: examples.toldWeightLimit });
    assert.equal(r.status, 200, r.text);
    const w = r.body.weight_limit;
    assert.equal(w.status, 'found');
    assert.equal(w.binding_constraint, 'decision_speed');
    const d = r.body.card.takeoff.decision;
    assert.equal(d.status, 'exists');
    assert.ok(d.upper.kt - d.lower.kt < 0.5, 'the bounds meet at the limit');
    assert.equal(d.lower_set_by, w.lower_bound);
    assert.equal(d.upper_set_by, w.upper_bound);
    const at = (weight_lb) => ({ ...examples.told, landing_rules: undefined, conditions: { ...examples.told.conditions, weight_lb } });
    const same = await main.request('POST', '/v1/told', { json: at(w.weight_lb) });
    assert.deepEqual(same.body.card, r.body.card, 'the card at the weight, as /v1/told gives it');
    const next = await main.request('POST', '/v1/told', { json: at(w.next_weight_lb) });
    assert.notEqual(next.body.card.takeoff.decision.status, 'exists');
  });
});

// ------------------------------------------------------------------ hardening

// Sends raw bytes on a connection of its own and reads until the server
// closes it (or `ms` pass); the status line's code, or 0.
function rawStatus(port, bytes, ms = 3000) {
  return new Promise((resolve) => {
    const socket = net.connect(port, '127.0.0.1');
    let text = '';
    const done = () => {
      socket.destroy();
      resolve(Number((/^HTTP\/1\.1 (\d{3})/.exec(text) ?? [])[1] ?? 0));
    };
    socket.on('data', (d) => (text += d.toString('latin1')));
    socket.on('end', done);
    socket.on('error', done);
    setTimeout(done, ms);
    socket.write(Buffer.from(bytes, 'latin1'));
  });
}

describe('hardening', () => {
  test('every run that ends without a solution still answers a body that matches the schema', async () => {
    // Light and heavy weights and fast control speeds reach every failure
    // status of the sample aircraft: trim_failed, liftoff_attitude_negative,
    // integration_limit, gamma_not_negative, approach_speed_not_found,
    // nosewheel_first. checkExchange validates each 200 body.
    const statuses = new Set();
    for (const weight_lb of [20000, 50000, 300000])
      for (const vmcg_kt of [65, 150, 250]) {
        const conditions = { weight_lb, runway_altitude_ft: 2500, atmosphere: { day: 'hot' } };
        const t = await main.request('POST', '/v1/takeoff', { json: { aircraft_id: SAMPLE, conditions, rules: { vmcg_kt, vmca_kt: 85 } } });
        const l = await main.request('POST', '/v1/landing', { json: { aircraft_id: SAMPLE, conditions, rules: { vmcg_kt, vmca_kt: 85 } } });
        assert.equal(t.status, 200);
        assert.equal(l.status, 200);
        statuses.add(t.body.result.status).add(l.body.result.status);
      }
    for (const s of ['trim_failed', 'liftoff_attitude_negative', 'integration_limit', 'gamma_not_negative'])
      assert.ok(statuses.has(s), `${s} not reached: ${[...statuses]}`);
  });

  test('null is absent for every optional field, and the schema says so', async () => {
    const withNulls = {
      aircraft_id: SAMPLE,
      aircraft: null,
      conditions: { weight_lb: 135000, runway_altitude_ft: null, headwind_kt: null, atmosphere: null },
      rules: { vmcg_kt: 65, vmca_kt: 85, flap_deg: null, braking_friction: null },
      options: null,
      accuracy: null,
    };
    assertRequestSchema('/v1/takeoff', 'post', withNulls, true);
    const a = await main.request('POST', '/v1/takeoff', { json: withNulls });
    const b = await main.request('POST', '/v1/takeoff', {
      json: { aircraft_id: SAMPLE, conditions: { weight_lb: 135000 }, rules: { vmcg_kt: 65, vmca_kt: 85 } },
    });
    assert.equal(a.status, 200, a.text);
    assert.deepEqual(a.body, b.body);
    // "aircraft_id": null beside an inline aircraft is the aircraft alone.
    const inline = { aircraft_id: null, aircraft: examples.aircraft, conditions: { weight_lb: 135000 }, rules: { vmcg_kt: 65 } };
    assertRequestSchema('/v1/takeoff', 'post', inline, true);
    assert.equal((await main.request('POST', '/v1/takeoff', { json: inline })).status, 200);
  });

  test('a body without Content-Type is taken as JSON', async () => {
    const r = await main.request('POST', '/v1/takeoff', { body: JSON.stringify(examples.takeoff), fresh: true });
    assert.equal(r.status, 200, r.text);
  });

  test('names are limited in characters, as the schema says, not in bytes', async () => {
    const named = (name) => ({ ...clone(examples.aircraft), name });
    assertRequestSchema('/v1/aircraft', 'post', named('é'.repeat(200)), true);
    assert.ok([200, 201].includes((await main.request('POST', '/v1/aircraft', { json: named('é'.repeat(200)) })).status));
    assertRequestSchema('/v1/aircraft', 'post', named('é'.repeat(201)), false);
    const r = await main.request('POST', '/v1/aircraft', { json: named('é'.repeat(201)) });
    assertProblem(r, 422, 'invalid-field', '/name');
  });

  test('text that is not UTF-8 is a 400 invalid-utf8 wherever it comes', async () => {
    for (const p of ['/%FF', '/v1/aircraft/%FF']) assertProblem(await main.request('GET', p), 400, 'invalid-utf8');
    assertProblem(await main.request('POST', '/v1/aircraft/%C0%AF/takeoff', { json: {} }), 400, 'invalid-utf8');
    assertProblem(await main.request('POST', '/v1/charts?format=%FF', { json: examples.charts }), 400, 'invalid-utf8');
    const bad = Buffer.concat([Buffer.from('{"aircraft_id":"'), Buffer.from([0xff]), Buffer.from('"}')]);
    assertProblem(await main.request('POST', '/v1/takeoff', { body: bad, headers: { 'Content-Type': 'application/json' } }), 400, 'invalid-utf8');
    const deck = Buffer.concat([Buffer.from('TITLE '), Buffer.from([0xe9]), Buffer.from('\n')]);
    const d = await main.request('POST', '/v1/decks', { body: deck, headers: { 'Content-Type': 'text/plain' } });
    assertProblem(d, 400, 'invalid-utf8');
    assert.equal(d.body.line, 1);
  });

  test('a number beyond a double is a 422 naming the field', async () => {
    const body = JSON.stringify(examples.takeoff).replace('"weight_lb":135000', '"weight_lb":1e309');
    assert.notEqual(body, JSON.stringify(examples.takeoff));
    assertProblem(await main.request('POST', '/v1/takeoff', { body, headers: { 'Content-Type': 'application/json' } }), 422,
      'invalid-field', '/conditions/weight_lb');
  });

  test('an id that is one segment as sent is an unknown aircraft', async () => {
    assertProblem(await main.request('GET', '/v1/aircraft/..%2F'), 404, 'unknown-aircraft');
  });

  test('framing RFC 9112 refuses is refused before routing, and the server stays up', async () => {
    const host = 'Host: t\r\n';
    assert.equal(await rawStatus(main.port, `POST /v1/takeoff HTTP/1.1\r\n${host}Content-Length: 2\r\nContent-Length: 3\r\n\r\n{}`), 400);
    assert.equal(await rawStatus(main.port, `POST /v1/takeoff HTTP/1.1\r\n${host}Content-Length: -1\r\n\r\n`), 400);
    assert.equal(await rawStatus(main.port, `POST /v1/takeoff HTTP/1.1\r\n${host}Transfer-Encoding: chunked\r\nContent-Length: 2\r\n\r\n`), 400);
    assert.equal(await rawStatus(main.port, `GET /healthz HTTP/1.1\r\n\r\n`), 400);
    assert.equal(await rawStatus(main.port, `BREW /healthz HTTP/1.1\r\n${host}\r\n`), 501);
    assert.equal(await rawStatus(main.port, `GET /healthz HTTP/3.0\r\n${host}\r\n`), 505);
    assert.equal(await rawStatus(main.port, `GET /healthz HTTP/1.1\r\n${host}X: ${'v'.repeat(33000)}\r\n\r\n`), 431);
    // Through fetch, so that each answer is checked against the document.
    assertProblem(await main.request('TRACE', '/v1/takeoff', { fresh: true }), 405, 'method-not-allowed');
    assert.equal((await main.request('GET', '/healthz')).status, 200);
  });
});

// ------------------------------------------------------------------ limits

describe('limits', () => {
  const big = JSON.stringify({ ...examples.aircraft, name: 'x'.repeat(200000) });

  test('413 body-too-large: 200 kB to a server with --max-body-bytes 100000', async () => {
    const r = await smallBody.request('POST', '/v1/aircraft', { body: big, fresh: true, headers: { 'Content-Type': 'application/json' } });
    assertProblem(r, 413, 'body-too-large');
    assert.deepEqual(r.body, componentExample('PayloadTooLarge', 'body-too-large'));
  });

  test('413 body-too-large: the same, sent chunked', async () => {
    const r = await smallBody.request('POST', '/v1/takeoff', { body: big, chunked: true, fresh: true, headers: { 'Content-Type': 'application/json' } });
    assertProblem(r, 413, 'body-too-large');
  });

  test('413 body-too-large: a deck over the limit', async () => {
    const deck = examples.deck + `C ${'x'.repeat(120)}\n`.repeat(1700);
    const r = await smallBody.request('POST', '/v1/decks', { body: deck, fresh: true, headers: { 'Content-Type': 'text/plain' } });
    assertProblem(r, 413, 'body-too-large');
  });

  test('after a 413 the connection is closed, or the next request on it is answered', async () => {
    // A client with a pool of keep-alive connections sends its next request on
    // the same connection: it must get that request's answer, not one to the
    // rest of the refused body read as requests.
    const socket = net.connect(smallBody.port, '127.0.0.1');
    await new Promise((resolve, reject) => socket.once('connect', resolve).once('error', reject));
    let received = '';
    let closed = false;
    socket.on('data', (d) => (received += d.toString('latin1')));
    socket.on('close', () => (closed = true));
    socket.on('error', () => (closed = true));
    socket.write(`POST /v1/aircraft HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\nContent-Length: ${big.length}\r\n\r\n`);
    socket.write(big);
    for (let i = 0; i < 100 && !received.includes('\r\n\r\n'); ++i) await sleep(10);
    assert.match(received, /^HTTP\/1\.1 413 /);
    if (!closed) socket.write('GET /healthz HTTP/1.1\r\nHost: test\r\n\r\n');
    for (let i = 0; i < 100 && !closed && !received.includes('{"status":"ok"}'); ++i) await sleep(10);
    socket.destroy();
    const answers = received.match(/HTTP\/1\.1 \d{3}[^\r]*/g);
    assert.ok(
      closed ? answers.length === 1 : received.includes('{"status":"ok"}') && answers.length === 2,
      `answers on the connection after the 413: ${answers.join(' | ')}`,
    );
  });

  test('413 body-too-large: the analyses\' routes, inline and by id', async () => {
    for (const [route] of analysisRoutes) {
      for (const p of [route, `/v1/aircraft/${SAMPLE}${route.slice(3)}`]) {
        const r = await smallBody.request('POST', p, { body: big, fresh: true, headers: { 'Content-Type': 'application/json' } });
        assertProblem(r, 413, 'body-too-large');
      }
    }
  });

  test('a body under the limit is served by that server', async () => {
    const r = await smallBody.request('POST', '/v1/takeoff', { json: examples.takeoff });
    assert.equal(r.status, 200, r.text);
  });

  test('503 overloaded with Retry-After past --max-in-flight; /healthz and /readyz are not shed', async () => {
    const slowBody = {
      ...S,
      weights_lb: Array.from({ length: 400 }, (_, i) => 100000 + 100 * i),
      runway_altitudes_ft: [0, 1000, 2000, 3000, 4000],
      takeoff_rules: { vmcg_kt: 65 },
    };
    const slow = shed.request('POST', '/v1/performance/matrix', { json: slowBody });
    let overloaded = null;
    let healthDuringLoad = null;
    const deadline = Date.now() + 20000;
    let slowDone = false;
    slow.then(() => (slowDone = true), () => (slowDone = true));
    while (!overloaded && !slowDone && Date.now() < deadline) {
      await sleep(25);
      const r = await shed.request('GET', '/v1/aircraft');
      if (r.status === 503) {
        overloaded = r;
        healthDuringLoad = [await shed.request('GET', '/healthz'), await shed.request('GET', '/readyz')];
      }
    }
    const done = await slow;
    assert.equal(done.status, 200, done.text);
    assert.ok(overloaded, 'no 503 while a 2000-case matrix was running on a server with --max-in-flight 1');
    assertProblem(overloaded, 503, 'overloaded');
    assert.deepEqual(overloaded.body, componentExample('Overloaded', 'overloaded'));
    assert.equal(overloaded.headers.get('retry-after'), '1');
    assert.deepEqual(healthDuringLoad.map((r) => r.status), [200, 200]);
  });
});

// ------------------------------------------------------------------ coverage

describe('coverage', () => {
  test('every response example was compared with a live answer', () => {
    // The answers the test servers cannot be brought to give here.
    const notLive = new Map([
      ['#/paths/~1readyz/get/responses/503/content/application~1json/examples/draining', 'only between SIGTERM and the exit'],
      ['#/components/responses/Refused/content/application~1problem+json/examples/request-timeout', 'takes 10 s of a slow client'],
    ]);
    const responseExamples = allExamples().map((e) => e.at).filter((at) => at.includes('/responses/'));
    assert.ok(responseExamples.length >= 40, `${responseExamples.length} response examples`);
    assert.deepEqual(responseExamples.filter((at) => !liveExamples.has(at) && !notLive.has(at)), []);
    assert.deepEqual([...notLive.keys()].filter((at) => !responseExamples.includes(at)), []);
  });

  test('every operation was answered with a 2xx', (t) => {
    // GET / may be a 404 when the binary was built without a web page.
    const answered = (template, method) =>
      [...seen].some((s) => s.startsWith(`${method.toUpperCase()} ${template} 2`)) ||
      (template === '/' && seen.has('GET / 404'));
    const unanswered = operations
      .filter(({ template, method }) => !answered(template, method))
      .map(({ template, method }) => `${method.toUpperCase()} ${template}`);
    const declared = operations.flatMap(({ template, method, op }) =>
      Object.keys(op.responses).map((status) => `${method.toUpperCase()} ${template} ${status}`),
    );
    const notExercised = declared.filter((d) => !seen.has(d));
    t.diagnostic(`${seen.size} (operation, status) pairs exercised; declared but not exercised: ${notExercised.length}`);
    assert.deepEqual(unanswered, []);
  });
});

describe('shutdown', () => {
  test('SIGTERM stops each server with exit code 0', async () => {
    for (const s of servers) {
      const { code, signal } = await s.stop();
      assert.equal(signal, null, 'ended by a signal: it did not stop on its own after SIGTERM');
      assert.equal(code, 0);
      assert.ok(s.log.some((l) => l.event === 'stopped'), 'no "stopped" log line');
    }
  });
});
