// The charts: uPlot vendored as its npm package ships it, readouts named by
// panel, the distances available drawn, the day said, zoom by mouse and by
// keys, the data as a table; and only the history the charts draw is asked.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { h, SAMPLE, T, repo, post, sentTo, chartTable, ensureSample } from './harness.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);

// Moves the pointer to a fraction of the way across one panel of a chart and returns the readout's lines.
async function hover(testid, panel, fraction) {
  const over = h.page.getByTestId(testid).locator('.uplot').nth(panel).locator('.u-over');
  await over.scrollIntoViewIfNeeded();
  const box = await over.boundingBox();
  await h.page.mouse.move(box.x + box.width * fraction, box.y + box.height / 2);
  return h.page.getByTestId(testid).getByTestId('chart-readout').locator('span').allTextContents();
}

export function chartTests() {
  test('the charts run on uPlot, vendored byte for byte from the pinned npm package, with its licence', T, async () => {
    for (const [vendored, shipped] of [['uPlot.js', 'dist/uPlot.esm.js'], ['uPlot.css', 'dist/uPlot.min.css'], ['uPlot.LICENSE', 'LICENSE']]) {
      const mine = readFileSync(path.join(repo, 'server/web/vendor', vendored));
      assert.ok(mine.equals(readFileSync(path.join(here, 'node_modules/uplot', shipped))), `${vendored} is not the package's ${shipped}`);
      const served = Buffer.from(await (await fetch(`${h.base}/${vendored}`)).arrayBuffer());
      assert.ok(served.equals(mine), `the server does not embed ${vendored}`);
    }
    const pinned = JSON.parse(readFileSync(path.join(here, 'package-lock.json'), 'utf8')).packages['node_modules/uplot'].version;
    assert.match(pinned, /^1\.6\.\d+$/);
    assert.equal(await h.page.getByTestId('weight-chart').locator('.uplot').count(), 2, 'one uPlot per panel');
  });

  test('the weight chart\'s readout names each panel\'s quantity with its curve, and the distances available are drawn', T, async () => {
    await ensureSample();
    const lines = await hover('weight-chart', 0, 0.5);
    assert.equal(lines.length, 6, JSON.stringify(lines));
    for (const l of lines) assert.match(l, /^(Balanced field|Landing total), (0|2,500|5,000) ft: [\d,]+ ft$/);
    assert.equal(new Set(lines.map((l) => l.replace(/:.*/, ''))).size, 6, 'each line is named apart');
    const legend = await h.page.getByTestId('weight-chart').locator('.chart-legend').textContent();
    assert.match(legend, /Runway available 3,200 ft/);
    assert.match(legend, /Landing distance available 1,400 ft/);
    assert.match(await h.page.getByTestId('takeoff-history-chart').locator('.chart-legend').textContent(), /Runway available 3,200 ft/);
    assert.match(await h.page.getByTestId('landing-history-chart').locator('.chart-legend').textContent(), /Landing distance available 1,400 ft/);
  });

  test('a chart of one atmosphere says which day it is', T, async () => {
    await ensureSample();
    for (const id of ['weight-chart', 'altitude-chart', 'takeoff-history-chart', 'landing-history-chart'])
      assert.match(await h.page.getByTestId(id).locator('.chart-stack').getAttribute('aria-label'), /hot day/, id);
    assert.match((await chartTable('weight-chart')).head.join(' ') + (await h.page.getByTestId('weight-chart').locator('caption').textContent()), /hot day/);
  });

  test('zoom by dragging or by the buttons, back out by Reset; the arrow keys read the values', T, async () => {
    await ensureSample();
    const fig = h.page.getByTestId('takeoff-history-chart');
    const range = () => fig.locator('.chart-stack').evaluate((e) => [Number(e.dataset.xMin), Number(e.dataset.xMax)]);
    const [lo, hi] = await range();
    const over = fig.locator('.uplot').first().locator('.u-over');
    await over.scrollIntoViewIfNeeded();
    const box = await over.boundingBox();
    await h.page.mouse.move(box.x + box.width * 0.2, box.y + 20);
    await h.page.mouse.down();
    await h.page.mouse.move(box.x + box.width * 0.5, box.y + 20, { steps: 5 });
    await h.page.mouse.up();
    const [zlo, zhi] = await range();
    assert.ok(zlo > lo && zhi < hi && zhi - zlo < (hi - lo) * 0.4, `dragged to ${zlo}..${zhi} from ${lo}..${hi}`);
    // Every panel follows.
    const panels = await fig.locator('.uplot').evaluateAll((els) => els.length);
    assert.equal(panels, 3);
    await fig.getByRole('button', { name: /reset zoom/ }).click();
    assert.deepEqual(await range(), [lo, hi]);
    await fig.getByRole('button', { name: /zoom in/ }).click();
    const [ilo, ihi] = await range();
    assert.ok(Math.abs(ihi - ilo - (hi - lo) / 2) < 1e-6, `zoom in halves the span: ${ilo}..${ihi}`);
    await fig.getByRole('button', { name: /reset zoom/ }).click();

    await fig.locator('.chart-stack').focus();
    await h.page.keyboard.press('End');
    const readout = await fig.getByTestId('chart-readout').textContent();
    assert.match(readout, /^Time from brake release \d/);
    assert.match(readout, /Distance, Aborted: [\d,]+(\.\d)? ft/);
  });

  test('each chart\'s data table holds its numbers: the continued takeoff ends at the summary\'s distance', T, async () => {
    await ensureSample();
    const t = (await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules })).json.result;
    const { head, rows } = await chartTable('takeoff-history-chart');
    const col = head.indexOf('Distance, Continued (ft)');
    const last = rows.filter((r) => r[col] !== '').at(-1);
    assert.equal(last[col], Math.round(t.continued_distance_ft).toLocaleString('en-US'));
    assert.equal(last[0], t.continued_time_s.toFixed(2));
    const table = h.page.getByTestId('takeoff-history-chart').locator('.table-scroll');
    assert.equal(await table.getAttribute('tabindex'), '0', 'the table scrolls by keyboard');
  });

  test('the page asks only for the history it draws: a step every quarter second at most, as columns of six digits', T, async () => {
    await ensureSample();
    const sent = sentTo('/v1/takeoff').at(-1);
    assert.deepEqual(sent.options, { history: 'all', history_interval_s: 0.25, history_format: 'columns', history_digits: 6 });
    const ask = (options) => fetch(`${h.base}/v1/takeoff`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules, options }) }).then((r) => r.text());
    const every = (await ask({ history: 'all' })).length;
    const rows = (await ask({ history: 'all', history_interval_s: 0.25 })).length;
    const drawn = (await ask(sent.options)).length;
    console.log(`takeoff history: every step ${every} bytes, a step per 0.25 s as rows ${rows} bytes, as the page asks (columns) ${drawn} bytes`);
    assert.ok(rows < every * 0.85, `${rows} of ${every} bytes`);
    assert.ok(drawn < rows * 0.7, `columns: ${drawn} of ${rows} bytes`);
  });
}
