// openapi.yaml as the contract test uses it: the parsed document, validators
// compiled from its schemas (JSON Schema 2020-12, $refs resolved into the
// document), and the check of one HTTP exchange against the operation and
// response the document declares for it.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import YAML from 'yaml';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repositoryRoot = path.resolve(here, '../..');
export const specPath = path.join(repositoryRoot, 'openapi.yaml');
export const specText = readFileSync(specPath, 'utf8');
export const spec = YAML.parse(specText);

const BASE = 'https://milstol.invalid/openapi.json';
const METHODS = ['get', 'put', 'post', 'delete', 'options', 'head', 'patch', 'trace'];

// strict: false because an OpenAPI schema carries keywords that are not JSON
// Schema's (discriminator, example); ajv ignores them.
const ajv = new Ajv2020({ strict: false, allErrors: true });
addFormats(ajv);
// The document minus its OpenAPI-only top: every "#/components/..." $ref in a
// schema resolves against it.
ajv.addSchema({ $id: BASE, paths: spec.paths, components: spec.components });

const escapeToken = (t) => String(t).replace(/~/g, '~0').replace(/\//g, '~1');
export const pointerOf = (...tokens) => '#/' + tokens.map(escapeToken).join('/');

export function resolvePointer(ref) {
  if (!ref.startsWith('#/')) throw new Error(`only local $refs are supported: ${ref}`);
  let node = spec;
  for (const raw of ref.slice(2).split('/')) {
    const token = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    if (node === undefined || node === null) break;
    node = node[token];
  }
  if (node === undefined) throw new Error(`dangling $ref ${ref}`);
  return node;
}

// Follows $refs; returns the object and the pointer it lives at.
export function deref(node, pointer) {
  let at = pointer;
  for (let hops = 0; node && typeof node === 'object' && node.$ref; ++hops) {
    if (hops > 20) throw new Error(`$ref loop at ${pointer}`);
    at = node.$ref;
    node = resolvePointer(node.$ref);
  }
  return { node, pointer: at };
}

const validators = new Map();
// A validator for the schema at `pointer` (a "#/..." JSON pointer into the document).
export function validatorAt(pointer) {
  let v = validators.get(pointer);
  if (!v) {
    // The pointer's tokens are already RFC 6901 escaped; ajv URI-decodes the
    // fragment before it unescapes them.
    const fragment = pointer.slice(2).split('/').map(encodeURIComponent).join('/');
    v = ajv.compile({ $ref: `${BASE}#/${fragment}` });
    validators.set(pointer, v);
  }
  return v;
}

export function validateAt(pointer, value) {
  const v = validatorAt(pointer);
  const ok = v(value);
  return { ok, errors: ok ? [] : v.errors.map((e) => `${e.instancePath || '/'} ${e.message} (${e.schemaPath})`) };
}

// ------------------------------------------------------------------ routes

const templates = Object.keys(spec.paths).map((template) => ({
  template,
  regex: new RegExp('^' + template.replace(/[.*+?^$()|[\]\\]/g, '\\$&').replace(/\{[^}]+\}/g, '[^/]+') + '$'),
  literal: !template.includes('{'),
}));

export function matchPath(urlPath) {
  const p = urlPath.split('?')[0];
  const hits = templates.filter((t) => t.regex.test(p));
  hits.sort((a, b) => Number(b.literal) - Number(a.literal));
  return hits[0]?.template;
}

export const operations = [];
for (const [template, item] of Object.entries(spec.paths))
  for (const method of METHODS) if (item[method]) operations.push({ template, method, op: item[method] });

// What the document says this request should get: the response object (and
// where it is) for `status`, or why there is none.
export function declaredResponse(method, urlPath, status) {
  const template = matchPath(urlPath);
  if (!template) {
    const { node, pointer } = deref({ $ref: '#/components/responses/NoSuchRoute' });
    return { template: null, key: `${method} <no route>`, expectStatus: 404, response: node, pointer };
  }
  const op = spec.paths[template][method.toLowerCase()];
  if (!op) {
    const { node, pointer } = deref({ $ref: '#/components/responses/MethodNotAllowed' });
    return { template, key: `${method} ${template} <no method>`, expectStatus: 405, response: node, pointer };
  }
  const code = String(status);
  const declared = op.responses[code] ?? op.responses.default;
  const where = pointerOf('paths', template, method.toLowerCase(), 'responses', op.responses[code] ? code : 'default');
  if (!declared) return { template, op, key: `${method} ${template}`, undeclared: true };
  const { node, pointer } = deref(declared, where);
  return { template, op, key: `${method} ${template}`, response: node, pointer };
}

const baseType = (contentType) => (contentType || '').split(';')[0].trim().toLowerCase();
const isJson = (type) => type === 'application/json' || type.endsWith('+json');

// Checks one exchange against the document; throws an Error listing every
// difference. Returns the parsed body (JSON) or the text.
export function checkExchange(method, urlPath, status, headers, text) {
  const d = declaredResponse(method, urlPath, status);
  const problems = [];
  if (d.undeclared) {
    throw new Error(
      `${method} ${urlPath}: status ${status} is not declared for ${d.key} ` +
        `(declared: ${Object.keys(d.op.responses).join(', ')}); body: ${text.slice(0, 400)}`,
    );
  }
  if (d.expectStatus && d.expectStatus !== status)
    problems.push(`expected ${d.expectStatus} for ${d.key}, got ${status}`);
  const response = d.response;
  for (const [name, raw] of Object.entries(response.headers ?? {})) {
    const { node: h, pointer: hp } = deref(raw, `${d.pointer}/headers/${escapeToken(name)}`);
    const value = headers.get(name);
    if (value === null) {
      if (h.required) problems.push(`missing header ${name}`);
      continue;
    }
    if (h.schema) {
      const r = validateAt(`${hp}/schema`, value);
      if (!r.ok) problems.push(`header ${name}: ${JSON.stringify(value)}: ${r.errors.join('; ')}`);
    }
  }
  let body = text;
  const type = baseType(headers.get('content-type'));
  if (response.content) {
    const entry = Object.entries(response.content).find(([k]) => baseType(k) === type);
    if (!entry) {
      problems.push(`content type ${type || '(none)'} is not one of ${Object.keys(response.content).join(', ')}`);
    } else {
      const [key, media] = entry;
      if (isJson(type)) {
        try {
          body = JSON.parse(text);
        } catch (e) {
          problems.push(`body is not JSON: ${e.message}`);
        }
      }
      if (media.schema && !problems.length) {
        const r = validateAt(`${d.pointer}/content/${escapeToken(key)}/schema`, body);
        if (!r.ok) problems.push(`body does not match ${d.pointer}/content/${key}/schema:\n    ${r.errors.slice(0, 12).join('\n    ')}`);
      }
    }
  } else if (text !== '') {
    problems.push(`the response declares no content, but has a body: ${text.slice(0, 200)}`);
  }
  if (problems.length)
    throw new Error(`${method} ${urlPath} -> ${status} (${d.key}):\n  ${problems.join('\n  ')}\n  body: ${text.slice(0, 600)}`);
  return { body, key: d.key };
}

// The JSON request body schema of an operation, for checking what the test sends.
export function requestSchemaPointer(template, method) {
  const op = spec.paths[template]?.[method.toLowerCase()];
  if (!op?.requestBody) return null;
  const { node, pointer } = deref(op.requestBody, pointerOf('paths', template, method.toLowerCase(), 'requestBody'));
  const key = Object.keys(node.content).find((k) => isJson(baseType(k)));
  return key ? `${pointer}/content/${escapeToken(key)}/schema` : null;
}

// Every example in the document with the schema it must match.
export function allExamples() {
  const found = [];
  const visit = (node, pointer) => {
    if (!node || typeof node !== 'object') return;
    if (Array.isArray(node)) return node.forEach((x, i) => visit(x, `${pointer}/${i}`));
    const isMediaOrParam = node.schema && (node.examples || node.example !== undefined) && !node.type;
    if (isMediaOrParam) {
      if (node.example !== undefined) found.push({ at: `${pointer}/example`, schema: `${pointer}/schema`, value: node.example });
      for (const [name, ex] of Object.entries(node.examples ?? {})) {
        const { node: e } = deref(ex);
        found.push({ at: `${pointer}/examples/${escapeToken(name)}`, schema: `${pointer}/schema`, value: e.value });
      }
    }
    for (const [k, v] of Object.entries(node)) if (k !== 'schema' && k !== 'examples') visit(v, `${pointer}/${escapeToken(k)}`);
  };
  visit(spec.paths, '#/paths');
  visit(spec.components, '#/components');
  return found;
}
