// What the browser tests share: the real milstol-server binary, Debian's
// Chromium driven by playwright-core, the API asked directly (node's fetch)
// for the answers the page must show, and helpers to read the page.
import { after, before } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repo = path.resolve(here, '..', '..');
const argBinary = process.argv.slice(2).find((a) => !a.startsWith('-') && !a.endsWith('.mjs'));
// A path given is taken from the current folder; the default from the repository root.
const given = argBinary || process.env.MILSTOL_SERVER_BINARY;
const binary = given ? path.resolve(given) : path.join(repo, 'build/server/milstol-server');
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
export const artifacts = path.join(repo, 'artifacts');

export const SAMPLE = {
  aircraft_id: 'milstol-1973-sample',
  conditions: { weight_lb: 135000, runway_altitude_ft: 2500, atmosphere: { day: 'hot' } },
  takeoff_rules: { vmcg_kt: 65, vmca_kt: 85, flap_deg: 25 },
  landing_rules: { flap_deg: 50, max_sink_rate_fps: 12 },
};
export const FAITHFUL = { mode: 'faithful' };
export const T = { timeout: 90000 };

// Shared by every test: h.base (the server's URL), h.page (the main page), h.context.
export const h = { base: '', page: null, context: null, posted: [], pageErrors: [] };
let server;
let userDataDir;

function startServer() {
  return new Promise((resolve, reject) => {
    if (!existsSync(binary)) return reject(new Error(`server binary not found: ${binary} (build it, or pass its path)`));
    const child = spawn(binary, ['--host', '127.0.0.1', '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    server = child; // stopped in after(), whatever happens here
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`server did not start in 15 s\nstdout: ${out}\nstderr: ${err}`));
    }, 15000);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      for (const line of out.split('\n')) {
        if (!line.includes('"listening"')) continue;
        try {
          const event = JSON.parse(line);
          clearTimeout(timer);
          child.stdout.removeAllListeners('data');
          child.stdout.resume(); // keep draining the request log
          resolve({ child, port: event.port });
          return;
        } catch {
          /* a partial line: wait for more */
        }
      }
    });
    child.stderr.on('data', (chunk) => (err += chunk));
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`server exited with ${code} before listening\nstdout: ${out}\nstderr: ${err}`));
    });
  });
}

// Script errors of every page are collected; the browser's log of a 4xx answer is the error tests' own.
export function watch(page) {
  page.setDefaultTimeout(20000);
  page.on('pageerror', (e) => h.pageErrors.push(String(e)));
  page.on('console', (m) => {
    if (m.type() === 'error' && !/Failed to load resource: the server responded with a status of 4\d\d/.test(m.text()))
      h.pageErrors.push(`console: ${m.text()}`);
  });
  return page;
}

// A page of its own (another viewport, a link opened afresh), at `url` once its aircraft list has loaded.
export async function openPage(url = '/', viewport = { width: 1440, height: 1000 }) {
  const page = watch(await h.context.newPage());
  await page.setViewportSize(viewport);
  await page.goto(h.base + url);
  await page.waitForSelector('body[data-ready="true"]');
  return page;
}

before(async () => {
  const started = await startServer();
  h.base = `http://127.0.0.1:${started.port}`;
  assert.ok(existsSync(chromiumPath), `${chromiumPath} is missing: apt-get install -y chromium`);
  userDataDir = mkdtempSync(path.join(tmpdir(), 'milstol-chromium-'));
  h.context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1440, height: 1000 },
    deviceScaleFactor: 1,
  });
  // Every font size the charts' canvases draw text at, scaled to CSS pixels (for the phone test).
  await h.context.addInitScript(() => {
    const fill = CanvasRenderingContext2D.prototype.fillText;
    window.__canvasTextPx = [];
    CanvasRenderingContext2D.prototype.fillText = function (...args) {
      const px = Number((/(\d+(?:\.\d+)?)px/.exec(this.font) || [])[1]);
      const box = this.canvas.getBoundingClientRect();
      if (px && box.width && this.canvas.width) window.__canvasTextPx.push((px * box.width) / this.canvas.width);
      return fill.apply(this, args);
    };
  });
  h.page = watch(h.context.pages()[0] || (await h.context.newPage()));
  h.page.on('request', (r) => {
    const url = new URL(r.url());
    if (r.method() === 'POST' && url.pathname.startsWith('/v1/')) h.posted.push({ path: url.pathname + url.search, body: r.postData() });
  });
  await h.page.goto(h.base + '/');
  await h.page.waitForSelector('body[data-ready="true"]');
}, { timeout: 60000 });

after(async () => {
  if (h.context) await h.context.close().catch(() => {});
  if (server && server.exitCode === null) {
    const stopped = new Promise((resolve) => server.once('exit', resolve));
    server.kill('SIGTERM');
    await Promise.race([stopped, new Promise((r) => setTimeout(r, 5000))]);
    if (server.exitCode === null) server.kill('SIGKILL');
  }
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
}, { timeout: 30000 });

export const sentTo = (route) => h.posted.filter((p) => p.path === route).map((p) => JSON.parse(p.body));

export async function post(route, body) {
  const res = await fetch(`${h.base}${route}`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  return { status: res.status, type: res.headers.get('content-type'), json: await res.json() };
}

// Runs the form as it stands and waits for every request of the run to be answered.
export async function run(page = h.page) {
  await page.getByTestId('run').click();
  await page.waitForSelector('body[data-state="done"]');
}

// Sample case, and every chart and analysis of it drawn.
export async function sample(page = h.page) {
  await page.getByTestId('sample-case').click();
  await settled(page);
}

// The sample case on the page, run now unless its current answer is up already.
export async function ensureSample(page = h.page) {
  const up = await page.evaluate(() => document.querySelector('[data-testid="told-card"]')?.dataset.state === 'current' &&
    location.search === '?c-weight_lb=135000&c-runway_altitude_ft=2500&c-atmosphere=hot');
  if (!up) await sample(page);
}

export async function settled(page = h.page) {
  await page.waitForSelector('body[data-state="done"]');
  for (const id of ['weight-chart', 'weight-limit-card', 'sensitivities-card'])
    await page.waitForSelector(`[data-testid="${id}"]:is([data-state="done"], [data-state="skipped"], [data-state="error"])`);
}

export const number = (text) => Number(text.replace(/[,\s]/g, '').replace('−', '-').replace(/(kt|ft|lb)$/, ''));
export const shown = (testid, page = h.page) => page.getByTestId(testid).first().textContent();

// A chart's data table: its header and rows of cell texts (opening it first).
export async function chartTable(testid, page = h.page) {
  const fig = page.getByTestId(testid);
  const details = fig.locator('details.chart-table');
  if (!(await details.getAttribute('open'))) await details.locator('summary').click();
  return fig.locator('details.chart-table table').evaluate((t) => ({
    head: [...t.tHead.rows[0].cells].map((c) => c.textContent),
    rows: [...t.tBodies[0].rows].map((r) => [...r.cells].map((c) => c.textContent)),
  }));
}

// The series of a chart's table: [{series, points}] (the cells that hold a number).
export async function chartSeries(testid, page = h.page) {
  const { head, rows } = await chartTable(testid, page);
  return head.slice(1).map((series, i) => ({ series, points: rows.filter((r) => r[i + 1] !== '').length }));
}

export const readText = (file) => readFileSync(path.join(repo, file));

// axe-core over the page as it stands: the serious and critical violations.
const axeSource = readFileSync(path.join(here, 'node_modules/axe-core/axe.min.js'), 'utf8');
export async function axeViolations(page) {
  if (!(await page.evaluate(() => Boolean(window.axe)))) await page.evaluate(`${axeSource}\n;0`);
  const result = await page.evaluate(() => window.axe.run(document, { resultTypes: ['violations'] }));
  return result.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.map((n) => n.target.join(' ')).slice(0, 5) }));
}
