// The runway, the wind and the rule set: the inputs go into `conditions` as
// the API takes them (and into the link), the wind's components are the
// server's, the unit toggles change what is shown and never what is sent,
// the far-25 figures are the server's (dashes when the run fails), and on a
// runway that declares TORA the card is the server's TOLD card.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { PDFDocument } from 'pdf-lib';
import { h, SAMPLE, FAITHFUL, T, artifacts, post, run, sample, settled, sentTo, shown, openPage, axeViolations, chartTable } from './harness.mjs';

const whole = (v) => Math.round(v).toLocaleString('en-US');
const one = (v) => Math.abs(v).toLocaleString('en-US', { minimumFractionDigits: 1, maximumFractionDigits: 1 });
const two = (v) => v.toLocaleString('en-US', { minimumFractionDigits: 2, maximumFractionDigits: 2 });
const text = async (testid, page = h.page) => (await shown(testid, page)).trim();

// Every runway, wind and altitude input the tests set; the rest keep the sample's values.
const SITE_INPUTS = ['c-altitude_source', 'c-runway_altitude_ft', 'c-field_elevation_ft', 'c-altimeter_setting', 'c-atmosphere', 'c-temperature_F',
  'c-wind_kind', 'c-headwind_kt', 'c-heading_deg', 'c-wind_from_deg', 'c-wind_speed_kt', 'c-wind_gust_kt', 'r-takeoff_run_available_ft',
  'r-clearway_ft', 'r-stopway_ft', 'r-landing_distance_available_ft', 'r-slope_percent', 'r-surface', 'r-rcr', 'rules-standard'];

async function openRunway(page = h.page) {
  if ((await page.locator('#runway-group').getAttribute('open')) === null) await page.locator('#runway-group > summary').click();
}

// Fills the form's inputs ({id: value}): a select is chosen, the rest typed.
async function fill(values, page = h.page) {
  await openRunway(page);
  for (const [id, v] of Object.entries(values)) {
    const e = page.locator(`#${id}`);
    if ((await e.evaluate((x) => x.tagName)) === 'SELECT') await e.selectOption(String(v));
    else await e.fill(String(v));
  }
}

// Back to the sample's 1973 runway: no runway input, the headwind, the pressure altitude, the 1973 rules.
async function plainRunway(page = h.page) {
  await fill({ 'c-altitude_source': 'pressure', 'c-wind_kind': 'component', 'r-surface': 'rules', 'rules-standard': 'milstol-1973' }, page);
  for (const id of ['r-takeoff_run_available_ft', 'r-clearway_ft', 'r-stopway_ft', 'r-landing_distance_available_ft', 'r-slope_percent'])
    await page.locator(`#${id}`).fill('');
}

// The sample's case (its rules are the page's own prefilled ones) on the 1973
// runway in the API's units with one sweep altitude (one charts request), then `values`.
async function sampleOnRunway(values, page = h.page) {
  await fill({ 'u-length': 'ft', 'u-temperature': 'F', 'u-pressure': 'inHg' }, page); // the API's own units, whatever a test before left
  await plainRunway(page);
  await fill({ 'c-weight_lb': 135000, 'c-runway_altitude_ft': 2500, 'c-atmosphere': 'hot', 'c-headwind_kt': '', 's-altitudes': 2500, ...values }, page);
}

async function clean(page, state) {
  const found = await axeViolations(page);
  assert.deepEqual(found, [], `${state}: ${JSON.stringify(found, null, 1)}`);
}

async function onePage(page, what) {
  for (const format of ['Letter', 'A4']) {
    const pages = (await PDFDocument.load(await page.pdf({ format, printBackground: true }))).getPageCount();
    assert.equal(pages, 1, `${what}, ${format}: ${pages} pages`);
  }
}

const WINDY = {
  weight_lb: 135000, runway_altitude_ft: 2500, atmosphere: { day: 'hot' },
  wind: { from_deg: 300, speed_kt: 15, gust_kt: 22 },
  runway: {
    heading_deg: 270, slope_percent: 0.5, surface: { rcr: 20 },
    distances: { takeoff_run_available_ft: 3500, clearway_ft: 300, stopway_ft: 200, landing_distance_available_ft: 3000 },
  },
};

export function runwayTests() {
  test('runway, wind and surface: the request carries them, the cards show the server\'s wind components, and a link brings them back', T, async () => {
    const page = h.page;
    await sample();
    // A clearway without a TORA: the server refuses it, and the page marks the clearway and says so in words.
    await fill({ 'r-clearway_ft': 300 });
    await run();
    const problem = page.locator('[data-testid="problem"]').first();
    await problem.waitFor();
    assert.match(await problem.locator('.problem-head').textContent(), /: check Clearway \(ft\)$/);
    assert.equal(await page.locator('#r-clearway_ft').getAttribute('aria-invalid'), 'true');
    assert.match(await problem.getByTestId('problem-detail').textContent(), /needs takeoff_run_available_ft/);
    await fill({
      's-altitudes': 2500, 'r-takeoff_run_available_ft': 3500, 'r-clearway_ft': 300, 'r-stopway_ft': 200, 'r-landing_distance_available_ft': 3000, 'r-slope_percent': 0.5,
      'r-surface': 'rcr', 'r-rcr': 20, 'c-wind_kind': 'reported', 'c-heading_deg': 270, 'c-wind_from_deg': 300, 'c-wind_speed_kt': 15, 'c-wind_gust_kt': 22,
    });
    assert.ok(!(await page.locator('#c-headwind_kt').isVisible()), 'a reported wind replaces the headwind component');
    assert.ok(!(await page.locator('#w-runway_length_available_ft').isVisible()), 'the TORA replaces the runway length of the weight limit');
    await run();
    await settled();
    assert.deepEqual(sentTo('/v1/takeoff').at(-1).conditions, WINDY);
    assert.deepEqual(sentTo('/v1/landing').at(-1).conditions, WINDY);
    const limitBody = sentTo('/v1/takeoff/weight-limit').at(-1);
    assert.ok(!('runway_length_available_ft' in limitBody), 'the weight limit is held to the TORA');
    assert.deepEqual(limitBody.conditions.runway, WINDY.runway);

    const api = (await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: WINDY, rules: SAMPLE.takeoff_rules, accuracy: FAITHFUL })).json.result;
    const w = api.runway.wind;
    assert.ok(w.headwind_kt > 0 && w.crosswind_kt !== 0, JSON.stringify(w));
    assert.equal(await text('takeoff-headwind'), `headwind ${one(w.headwind_kt)} kt`);
    assert.equal(await text('takeoff-crosswind'), `crosswind ${one(w.crosswind_kt)} kt from the ${w.crosswind_kt > 0 ? 'right' : 'left'}`);
    assert.match(await text('takeoff-runway'), new RegExp(`TORA 3,500 ft, TODA 3,800 ft, ASDA 3,700 ft, LDA 3,000 ft`));
    assert.match(await text('told-wind'), new RegExp(`from 300° at 15 gusting 22 kt, runway 270°: headwind ${one(w.headwind_kt)} kt`));
    // A TORA under the military rules: the card is the server's, for the same conditions.
    assert.equal(await page.locator('[data-testid="problem"]').count(), 0);
    assert.deepEqual(sentTo('/v1/told').at(-1).conditions, WINDY);
    const card = (await post('/v1/told', sentTo('/v1/told').at(-1))).json.card;
    assert.equal(await text('told-s1'), card.takeoff.decision.s1 ? `${card.takeoff.decision.s1.card_kt} kt` : 'NONE');

    const url = page.url();
    for (const q of ['r-takeoff_run_available_ft=3500', 'c-wind_kind=reported', 'r-surface=rcr', 'r-rcr=20', 'c-wind_gust_kt=22'])
      assert.ok(url.includes(q), `${q} in ${url}`);
    const values = Object.fromEntries(await Promise.all(SITE_INPUTS.map(async (id) => [id, await page.locator(`#${id}`).inputValue()])));
    const other = await openPage(new URL(url).search);
    await settled(other);
    for (const id of SITE_INPUTS) assert.equal(await other.locator(`#${id}`).inputValue(), values[id], id);
    assert.equal(await text('takeoff-crosswind', other), await text('takeoff-crosswind'));
    assert.deepEqual(sentTo('/v1/takeoff').at(-1).conditions, WINDY, 'the link sends the same case');
    await other.close();
  });

  test('units: m, °C and hPa show the same case, check what is typed in them, and send the same request', T, async () => {
    const page = h.page;
    await fill({ 'c-altitude_source': 'field', 'c-field_elevation_ft': 2500, 'c-altimeter_setting': 30.12, 'c-atmosphere': 'temperature', 'c-temperature_F': 95 });
    await run();
    const before = sentTo('/v1/takeoff').at(-1);
    assert.deepEqual(before.conditions.field, { elevation_ft: 2500, altimeter_setting: 30.12 });
    assert.deepEqual(before.conditions.atmosphere, { day: 'temperature', temperature_F: 95 });
    const feetReport = await text('takeoff-runway');

    await page.locator('#u-length').selectOption('m');
    await page.locator('#u-temperature').selectOption('C');
    await page.locator('#u-pressure').selectOption('hPa');
    const shownNow = async (id) => page.locator(`#${id}`).inputValue();
    assert.equal(await shownNow('c-field_elevation_ft'), '762');
    assert.equal(await shownNow('r-takeoff_run_available_ft'), '1066.8');
    assert.equal(await shownNow('r-landing_distance_available_ft'), '914.4');
    assert.equal(await shownNow('c-temperature_F'), '35');
    assert.equal(await shownNow('c-altimeter_setting'), (30.12 * 33.8638866667).toFixed(2).replace(/0+$/, '').replace(/\.$/, ''));
    assert.equal((await page.locator('#c-field_elevation_ft-row .unit').textContent()).trim(), 'm');
    assert.equal((await page.locator('#c-altimeter_setting-row .unit').textContent()).trim(), 'hPa');
    assert.ok(await page.locator('#stale').isHidden(), 'other units are the same case');
    const report = await text('takeoff-runway');
    assert.notEqual(report, feetReport);
    assert.match(report, /Declared: TORA 1,067 m, TODA 1,158 m, ASDA 1,128 m, LDA 914 m\./);
    assert.match(report, /35\.?\d* °C/);
    assert.match(await text('told-altitude'), /^field 762 m, QNH 1,019\.98 hPa/);

    await run();
    assert.deepEqual(sentTo('/v1/takeoff').at(-1), before, 'the same request in other units');
    // What is typed is in the unit shown, checked against the rule in that unit, and sent in the API's.
    await page.locator('#r-takeoff_run_available_ft').fill('-5');
    assert.match(await page.locator('#r-takeoff_run_available_ft-error').textContent(), /-5 is not/);
    assert.match(await page.locator('#r-takeoff_run_available_ft-error').textContent(), / m\b/);
    await page.locator('#r-takeoff_run_available_ft').fill('1066.8');
    // The altimeter's range is its unit's (the served range_by_unit): 1,200 hPa is above 32.5 inHg.
    await page.locator('#c-altimeter_setting').fill('1200');
    assert.match(await page.locator('#c-altimeter_setting-error').textContent(), /1,200 is not/);
    assert.match(await page.locator('#c-altimeter_setting-error').textContent(), / hPa\b/);
    await page.locator('#c-altimeter_setting').fill(String(30.12 * 33.8638866667));
    await page.locator('#c-temperature_F').fill('40');
    // The link holds the case in the API's units, as the request would.
    const query = new URLSearchParams(await page.evaluate(() => location.search));
    assert.equal(query.get('r-takeoff_run_available_ft'), '3500');
    assert.equal(query.get('c-temperature_F'), '104');
    assert.equal(query.get('u-length'), 'm');

    for (const [id, v] of [['u-length', 'ft'], ['u-temperature', 'F'], ['u-pressure', 'inHg']]) await page.locator(`#${id}`).selectOption(v);
    assert.equal(await shownNow('c-field_elevation_ft'), '2500');
    assert.equal(await shownNow('r-takeoff_run_available_ft'), '3500');
    assert.equal(await shownNow('c-temperature_F'), '104');
    assert.equal(await shownNow('c-altimeter_setting'), '30.12');
  });

  test('units: the result cards\' distances show in m from the answer the page got, their labels say m, and back in ft; no request', T, async () => {
    const page = h.page;
    await sampleOnRunway({ 'w-runway_length_available_ft': 3200 });
    const answer = page.waitForResponse((r) => new URL(r.url()).pathname === '/v1/takeoff' && r.request().method() === 'POST');
    const landingAnswer = page.waitForResponse((r) => new URL(r.url()).pathname === '/v1/landing' && r.request().method() === 'POST');
    await run();
    await settled();
    const t = (await (await answer).json()).result;
    const l = (await (await landingAnswer).json()).result;
    const bfl = t.balanced_field_length_ft;
    const sent = h.posted.length;
    const label = (id) => page.locator(`#${id} + [data-unit]`).textContent();
    const metres = (v) => one(Number((v / (1 / 0.3048)).toPrecision(12))); // as units.js converts, to a tenth
    assert.equal(await text('balanced-field-ft'), one(bfl));
    assert.equal(await label('balanced-field-ft'), 'ft');

    await page.locator('#u-length').selectOption('m');
    assert.equal(await text('balanced-field-ft'), metres(bfl));
    assert.equal(await label('balanced-field-ft'), 'm');
    assert.equal(await text('aborted-distance-ft'), metres(t.aborted_distance_ft));
    assert.equal(await page.locator('#seg-stop-ft').textContent(), metres(t.segments.stop_from_v1_ft));
    assert.equal(await text('landing-total-ft'), metres(l.total_distance_ft));
    assert.equal(await label('landing-total-ft'), 'm');
    assert.match(await page.locator('#takeoff-limit-sub').textContent(), / m of the 975 m available: margin [\d.,]+ m;/);
    assert.match(await page.locator('#obstacle-note').textContent(), /^over a 15 m obstacle$/);
    // The TOLD card is in ft whatever the toggle says.
    assert.match(await text('told-field'), / ft of 3,200 ft available: /);
    assert.equal(h.posted.length, sent, 'switching units sends nothing');

    await page.locator('#u-length').selectOption('ft');
    assert.equal(await text('balanced-field-ft'), one(bfl));
    assert.equal(await label('balanced-field-ft'), 'ft');
    assert.match(await page.locator('#takeoff-limit-sub').textContent(), / ft of the 3,200 ft available: margin [\d.,]+ ft;/);
    const before = sentTo('/v1/takeoff').at(-1);
    await page.locator('#u-length').selectOption('m');
    await run();
    assert.deepEqual(sentTo('/v1/takeoff').at(-1), before, 'the same request in m');
    assert.equal(await text('balanced-field-ft'), metres(bfl));
    await page.locator('#u-length').selectOption('ft');
  });

  test('units: the charts, the sensitivities and the comparison show m from the answers the page got, and back in ft; no request', T, async () => {
    const page = h.page;
    await sampleOnRunway({ 'w-runway_length_available_ft': 3200 });
    const answer = (path) => page.waitForResponse((r) => new URL(r.url()).pathname === path && r.request().method() === 'POST').then((r) => r.json());
    const answers = Promise.all(['/v1/takeoff', '/v1/takeoff/sensitivities'].map(answer));
    await run();
    await settled();
    const [t, sens] = await answers;
    await page.getByTestId('pin').click();
    await page.waitForSelector('[data-testid="compare"]:not([hidden])');
    const sent = h.posted.length;
    const metres = (v) => Number((v / (1 / 0.3048)).toPrecision(12)); // as units.js converts
    // chart.js's numbers: whole above 1,000, a tenth above 100, else hundredths.
    const chartNumber = (v) => { const d = Math.abs(v) >= 1000 ? 0 : Math.abs(v) >= 100 ? 1 : 2; return v.toLocaleString('en-US', { minimumFractionDigits: d, maximumFractionDigits: d }); };
    const axis = (chart, panel) => page.getByTestId(chart).locator(`[data-panel="${panel}"]`).getAttribute('data-y-label');
    const continuedEnd = async (unit) => {
      const { head, rows } = await chartTable('takeoff-history-chart');
      const col = head.indexOf(`Distance, Continued (${unit})`);
      assert.ok(col > 0, `a column in ${unit}: ${head.join(' | ')}`);
      return rows.filter((r) => r[col] !== '').at(-1)[col];
    };
    const compared = () => page.getByTestId('compare-row').evaluateAll((trs) =>
      Object.fromEntries(trs.map((tr) => [tr.cells[0].firstChild.textContent.trim(), [tr.cells[1].textContent, tr.cells[2].textContent]])));
    const sensLabel = (key) => page.locator(`#sens-${key}-unit`).textContent();
    const weightSens = () => text('sens-takeoff-weight');
    const signed = (v) => (v > 0 ? '+' : '') + two(v);
    assert.equal(await axis('takeoff-history-chart', 'Distance'), 'Distance (ft)');
    assert.equal(await continuedEnd('ft'), chartNumber(t.result.continued_distance_ft));
    assert.equal(await weightSens(), signed(sens.sensitivities.weight.ft_per_1000_lb));

    await page.locator('#u-length').selectOption('m');
    assert.equal(await axis('takeoff-history-chart', 'Distance'), 'Distance (m)');
    assert.equal(await axis('landing-history-chart', 'Distance'), 'Distance (m)');
    assert.equal(await axis('weight-chart', 'Balanced field'), 'Balanced field (m)');
    assert.equal(await continuedEnd('m'), chartNumber(metres(t.result.continued_distance_ft)));
    const readout = page.getByTestId('takeoff-history-chart').getByTestId('chart-readout');
    await page.getByTestId('takeoff-history-chart').locator('.chart-stack').focus();
    await page.keyboard.press('Home');
    assert.match(await readout.textContent(), /Distance, All engines: [\d,.]+ m(?!\w)/);
    assert.match(await readout.textContent(), /Airspeed, All engines: [\d,.]+ kt/, 'speeds stay in kt');
    assert.equal(await sensLabel('weight'), '(m per 1,000 lb)');
    assert.equal(await sensLabel('runway_altitude'), '(m per 1,000 m)');
    assert.equal(await weightSens(), signed(metres(sens.sensitivities.weight.ft_per_1000_lb)));
    const altitude = sens.sensitivities.runway_altitude;
    assert.equal(await text('sens-takeoff-runway_altitude'), altitude.ft_per_1000_ft == null ? '—' : signed(altitude.ft_per_1000_ft), 'a length per length is the same number');
    assert.ok((await page.locator('#sens-takeoff-runway_altitude-how').textContent()).endsWith(`${one(metres(Math.abs(altitude.step_ft)))} m`), 'the altitude step in m');
    const field = (await compared())['Balanced field length'];
    const bflM = Math.ceil(metres(t.result.balanced_field_length_ft)).toLocaleString('en-US');
    assert.match(field[0], new RegExp(`^${bflM} m of 975 m available: [\\d,]+ m to spare$`));
    assert.equal(field[0], field[1]);
    assert.match((await compared())['Engine-out climb at liftoff'][0], / ft\/min$/, 'rates stay in ft/min');
    assert.equal(h.posted.length, sent, 'switching units sends nothing');

    await page.locator('#u-length').selectOption('ft');
    assert.equal(await axis('takeoff-history-chart', 'Distance'), 'Distance (ft)');
    assert.equal(await axis('weight-chart', 'Balanced field'), 'Balanced field (ft)');
    assert.equal(await continuedEnd('ft'), chartNumber(t.result.continued_distance_ft));
    assert.equal(await sensLabel('weight'), '(ft per 1,000 lb)');
    assert.equal(await weightSens(), signed(sens.sensitivities.weight.ft_per_1000_lb));
    assert.match((await compared())['Balanced field length'][0], new RegExp(`^${Math.ceil(t.result.balanced_field_length_ft).toLocaleString('en-US')} ft of 3,200 ft available: `));
    assert.equal(h.posted.length, sent, 'switching back sends nothing');
    await page.getByTestId('unpin').click();
  });

  test('the TOLD card on a declared TORA is the server\'s: S1, refusal, minimum go and CFL as it prints them, one page; no S1 said in words', T, async () => {
    const page = h.page;
    await sampleOnRunway({ 'r-takeoff_run_available_ft': 2500 });
    await run();
    await settled();
    await page.waitForSelector('[data-testid="told-card"][data-state="current"]');
    const body = sentTo('/v1/told').at(-1);
    assert.deepEqual(body, {
      aircraft_id: SAMPLE.aircraft_id, accuracy: FAITHFUL, takeoff_rules: SAMPLE.takeoff_rules, landing_rules: SAMPLE.landing_rules,
      conditions: { ...SAMPLE.conditions, runway: { distances: { takeoff_run_available_ft: 2500 } } },
    });
    const card = (await post('/v1/told', body)).json.card;
    const t = card.takeoff;
    console.log(`TOLD card on 2,500 ft: S1 ${t.decision.s1.card_kt}, refusal ${t.refusal.speed.card_kt}, minimum go ${t.minimum_go.speed.card_kt}, CFL ${t.critical_field_length.card_ft} ft`);
    assert.equal(await page.getByTestId('told-card').getAttribute('data-card'), 'military');
    assert.equal(await text('told-s1'), `${t.decision.s1.card_kt} kt`);
    assert.equal(await text('told-refusal'), `${t.refusal.speed.card_kt} kt: the highest that stops within ASDA 2,500 ft`);
    assert.equal(await text('told-minimum-go'), `${t.minimum_go.speed.card_kt} kt: the lowest that goes within TORA 2,500 ft`);
    const cfl = t.critical_field_length.card_ft;
    assert.equal(await text('told-cfl'), `${whole(cfl)} ft of TORA 2,500 ft: ${whole(2500 - cfl)} ft to spare`);
    assert.equal(await text('told-vr'), `${t.rotation_speed.card_kt} kt`);
    assert.equal(await text('told-vlof'), `${t.liftoff_speed.card_kt} kt`);
    assert.equal(await text('told-climb-out'), `${t.climb_out_speed.card_kt} kt`);
    assert.equal(await text('told-reference-zero'), t.reference_zero ? `${whole(t.reference_zero.card_ft)} ft` : '— (not reached, engine out at S1)');
    assert.equal(await text('told-approach'), `${card.landing.approach_speed.card_kt} kt`);
    // The landing is held to the TORA when no LDA is declared.
    assert.match(await text('told-landing-field'), new RegExp(`^${whole(card.landing.total_distance.card_ft)} ft of TORA 2,500 ft`));
    const limitBody = sentTo('/v1/told/weight-limit').at(-1);
    assert.equal(limitBody.min_weight_lb, 100000);
    assert.ok(!('weight_lb' in limitBody.conditions));
    const limit = (await post('/v1/told/weight-limit', limitBody)).json.weight_limit;
    const heaviest = Math.floor(limit.weight_lb);
    assert.equal(await text('told-s1-limit'), `${whole(heaviest)} lb: ${whole(heaviest - 135000)} lb under the 135,000 lb of this case`);
    await onePage(page, 'the TOLD card on 2,500 ft');
    await openRunway();
    await clean(page, 'the runway inputs open, the TOLD card');
    await page.emulateMedia({ media: 'print' });
    try {
      await page.setViewportSize({ width: 816, height: 1056 });
      await page.screenshot({ path: path.join(artifacts, 'told-card-tora.png'), fullPage: true });
    } finally {
      await page.emulateMedia({ media: null });
      await page.setViewportSize({ width: 1440, height: 1000 });
    }

    await page.getByTestId('pin').click();
    await page.locator('#r-takeoff_run_available_ft').fill('2200');
    await run();
    await page.waitForSelector('[data-testid="told-card"]:is([data-state="current"], [data-state="failed"])');
    const short = (await post('/v1/told', sentTo('/v1/told').at(-1))).json.card;
    assert.equal(short.status, 'no_decision_speed');
    const d = short.takeoff.decision;
    assert.equal(await text('told-s1'), 'NONE');
    assert.equal(await text('told-s1-window'), `none: short by ${one(d.shortfall_kt)} kt`);
    const words = await text('told-no-decision');
    assert.match(words, /^NO DECISION SPEED: /);
    assert.ok(words.includes(`${one(d.shortfall_kt)} kt above the highest it can stop from (${d.upper.card_kt} kt`) || words.includes(`at least ${one(d.shortfall_kt)} kt short`), words);
    const warned = await text('told-warnings');
    assert.ok(warned.includes(`NO DECISION SPEED (S1): short by ${one(d.shortfall_kt)} kt; the takeoff block says why.`), warned);
    await onePage(page, 'the TOLD card without an S1');
    // Side by side: the TORA differs, and so does the S1.
    const rows = await page.getByTestId('compare-row').evaluateAll((trs) =>
      Object.fromEntries(trs.map((tr) => [tr.cells[0].firstChild.textContent.trim(), [tr.cells[1].textContent, tr.cells[2].textContent]])));
    assert.deepEqual(rows['TORA (ft)'], ['2500', '2200']);
    assert.deepEqual(rows['S1 decision speed (TOLD card)'], [`${t.decision.s1.card_kt} kt`, 'none']);
    await page.getByTestId('unpin').click();
  });

  test('far-25: the civil figures are the server\'s against the declared distances, and dashes when the run fails', T, async () => {
    const page = h.page;
    await sampleOnRunway({
      'rules-standard': 'far-25', 'c-weight_lb': 110000, 'r-takeoff_run_available_ft': 3500, 'r-landing_distance_available_ft': 3000,
      'c-wind_kind': 'reported', 'c-heading_deg': 270, 'c-wind_from_deg': 300, 'c-wind_speed_kt': 12, 'c-wind_gust_kt': '',
    });
    const cards = sentTo('/v1/told').length;
    await run();
    await settled();
    assert.equal(sentTo('/v1/told').length, cards, 'no military TOLD card under far-25');
    const sent = sentTo('/v1/takeoff').at(-1);
    assert.equal(sent.rules.standard, 'far-25');
    assert.equal(sentTo('/v1/landing').at(-1).rules.standard, 'far-25');
    const f = (await post('/v1/takeoff', sent)).json.result.far25;
    const tod = Math.ceil(f.takeoff_distance.distance_ft);
    const toda = f.declared_distance_checks.takeoff_distance_available.available_ft;
    assert.match(await text('far25-tod'), new RegExp(`^${whole(tod)} ft of ${whole(toda)} ft TODA: `));
    assert.match(await text('far25-asd'), new RegExp(`^${whole(Math.ceil(f.accelerate_stop.distance_ft))} ft of `));
    assert.match(await text('far25-v1'), new RegExp(`^${two(f.v1_kt)} kt \\(${f.v1_choice}`));
    assert.match(await text('far25-second-segment'), new RegExp(`^${two(f.second_segment.gradient_percent)} % of`));
    const l = (await post('/v1/landing', sentTo('/v1/landing').at(-1))).json.result.far25;
    assert.match(await text('far25-required-landing'), new RegExp(`^${whole(Math.ceil(l.required_landing_distance_ft))} ft of 3,000 ft LDA: `));
    assert.equal(await page.getByTestId('told-card').getAttribute('data-card'), 'far-25');
    assert.equal(await text('told-far25-tod'), await text('far25-tod'));
    // In m the card's far-25 figures are rounded in m (up for a distance); the TOLD card's stay in ft.
    await page.locator('#u-length').selectOption('m');
    const m = (v) => Number((v / (1 / 0.3048)).toPrecision(12));
    assert.match(await text('far25-tod'), new RegExp(`^${whole(Math.ceil(m(f.takeoff_distance.distance_ft)))} m of ${whole(m(toda))} m TODA: `));
    assert.match(await text('far25-required-landing'), new RegExp(`^${whole(Math.ceil(m(l.required_landing_distance_ft)))} m of 914 m LDA: `));
    assert.match(await text('told-far25-tod'), new RegExp(`^${whole(tod)} ft of ${whole(toda)} ft TODA: `));
    await page.locator('#u-length').selectOption('ft');
    assert.equal(await text('told-far25-tod'), await text('far25-tod'));
    await onePage(page, 'the far-25 card');
    await clean(page, 'far-25');

    // The sample's own weight reaches no screen with an engine out: no far-25 takeoff, every figure a dash.
    await page.locator('#c-weight_lb').fill('135000');
    await run();
    assert.equal(await page.getByTestId('takeoff-status').getAttribute('data-status'), 'screen_not_reached');
    for (const id of ['far25-tod', 'far25-asd', 'far25-tor', 'far25-v1']) assert.equal(await text(id), '—', id);
    assert.match(await text('takeoff-far25'), /No far-25 takeoff: With an engine failed the climb does not reach the screen height/);
    assert.match(await text('told-takeoff-failed'), /^NO VALID TAKEOFF: /);

    await plainRunway();
  });
}
