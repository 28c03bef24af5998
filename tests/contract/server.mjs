// Starts the real milstol-server binary on a free port and talks to it.
import { spawn } from 'node:child_process';
import { appendFileSync } from 'node:fs';
import http from 'node:http';
import { createInterface } from 'node:readline';

import { checkExchange } from './spec.mjs';

const started = new Set();
// "METHOD /template status" for every exchange checked, for the coverage report.
export const seen = new Set();
process.on('exit', () => {
  for (const child of started) if (child.exitCode === null) child.kill('SIGKILL');
});

// Spawns `binary --port 0 --host 127.0.0.1 ...args` and waits for its
// {"event":"listening","port":N} log line.
export async function startServer(binary, args = []) {
  const child = spawn(binary, ['--port', '0', '--host', '127.0.0.1', ...args], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  started.add(child);
  if (process.env.MILSTOL_CONTRACT_PIDFILE) appendFileSync(process.env.MILSTOL_CONTRACT_PIDFILE, `${child.pid}\n`);
  const log = [];
  let stderr = '';
  child.stderr.on('data', (d) => (stderr += d));
  const exited = new Promise((resolve) => child.on('exit', (code, signal) => resolve({ code, signal })));
  const port = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`${binary}: no "listening" line within 15 s; stderr: ${stderr}`)), 15000);
    createInterface({ input: child.stdout }).on('line', (line) => {
      let entry = null;
      try {
        entry = JSON.parse(line);
      } catch {
        entry = { unparsed: line };
      }
      log.push(entry);
      if (entry.event === 'listening') {
        clearTimeout(timer);
        resolve(entry.port);
      }
    });
    child.on('error', (e) => {
      clearTimeout(timer);
      reject(e);
    });
    exited.then(({ code, signal }) => {
      clearTimeout(timer);
      reject(new Error(`${binary} ${args.join(' ')} exited (${code ?? signal}) before listening: ${stderr}`));
    });
  });
  const server = {
    port,
    base: `http://127.0.0.1:${port}`,
    log,
    exited,
    // SIGTERM, then SIGKILL after `grace_ms`; resolves to the exit.
    async stop(grace_ms = 10000) {
      if (child.exitCode !== null || child.signalCode !== null) return exited;
      child.kill('SIGTERM');
      const timer = setTimeout(() => child.kill('SIGKILL'), grace_ms);
      const result = await exited;
      clearTimeout(timer);
      return result;
    },
    // Sends a request and checks the exchange against openapi.yaml (fresh: on
    // a connection of its own, closed after it, not one of fetch's pooled
    // keep-alive connections); returns {status, headers, text, body}.
    // Sends a request and checks the exchange against openapi.yaml; returns
    // {status, headers, text, body} (body parsed when JSON).
    async request(method, urlPath, { body, headers = {}, json, chunked = false, fresh = false } = {}) {
      const init = { method, headers: { ...headers }, redirect: 'manual' };
      if (json !== undefined) {
        init.body = JSON.stringify(json);
        init.headers['Content-Type'] ??= 'application/json';
      } else if (body !== undefined) {
        init.body = body;
      }
      if (chunked && init.body !== undefined && !fresh) {
        const bytes = Buffer.from(init.body);
        init.body = new ReadableStream({
          start(controller) {
            for (let i = 0; i < bytes.length; i += 16384) controller.enqueue(bytes.subarray(i, i + 16384));
            controller.close();
          },
        });
        init.duplex = 'half';
      }
      const response = fresh
        ? await onFreshConnection(this.port, method, urlPath, init.headers, init.body === undefined ? undefined : Buffer.from(json !== undefined ? init.body : body), chunked)
        : await fetch(this.base + urlPath, init);
      const text = await response.text();
      const checked = checkExchange(method, urlPath, response.status, response.headers, text);
      seen.add(`${checked.key} ${response.status}`);
      return { status: response.status, headers: response.headers, text, body: checked.body, key: checked.key };
    },
  };
  return server;
}

// One request on a new connection (node:http, no agent), for requests after
// which the server may leave the connection unusable (an early 413). Resolves
// to what fetch would: status, Headers, text().
function onFreshConnection(port, method, urlPath, headers, body, chunked) {
  return new Promise((resolve, reject) => {
    const h = { ...headers, Connection: 'close' };
    if (body !== undefined && !chunked) h['Content-Length'] = String(body.length);
    const req = http.request({ host: '127.0.0.1', port, method, path: urlPath, headers: h, agent: false }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => {
        const hs = new Headers();
        for (const [k, v] of Object.entries(res.headers)) hs.set(k, Array.isArray(v) ? v.join(', ') : v);
        const text = Buffer.concat(chunks).toString('utf8');
        resolve({ status: res.statusCode, headers: hs, text: async () => text });
      });
      res.on('error', reject);
    });
    // The server may answer before it has read the whole body and close the
    // connection; a write error after the answer is not a failure.
    req.on('error', (e) => reject(new Error(`${method} ${urlPath}: ${e.message} before a response`)));
    if (body !== undefined) {
      for (let i = 0; i < body.length; i += 16384) req.write(body.subarray(i, i + 16384));
    }
    req.end();
  });
}
