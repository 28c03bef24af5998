// The TOLD card: today's figures as a crew reads them (whole knots, distances
// against what is available with the margin, weight against the field limit,
// warnings in words), printed on one page of Letter and of A4.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { PDFDocument } from 'pdf-lib';
import { h, SAMPLE, FAITHFUL, T, artifacts, post, sample, shown } from './harness.mjs';

const whole = (v) => Math.round(v).toLocaleString('en-US');

export function toldTests() {
  test('the TOLD card gives whole-knot speeds, distances against what is available, and weights against the field limits', T, async () => {
    await sample();
    const t = (await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules })).json.result;
    const l = (await post('/v1/landing', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.landing_rules })).json.result;
    const site = { runway_altitude_ft: 2500, atmosphere: { day: 'hot' } };
    const limit = async (phase, key, available) => (await post(`/v1/${phase}/weight-limit`, {
      aircraft_id: SAMPLE.aircraft_id, conditions: site, rules: SAMPLE[`${phase}_rules`], accuracy: FAITHFUL,
      [key]: available, min_weight_lb: 100000, max_weight_lb: 160000,
    })).json.weight_limit.weight_lb;
    assert.equal(await shown('told-v1'), `${Math.round(t.v1_kt)} kt`);
    assert.equal(await shown('told-vr'), `${Math.round(t.vr_kt)} kt`);
    assert.equal(await shown('told-vlof'), `${Math.round(t.vlof_kt)} kt`);
    const field = Math.ceil(t.balanced_field_length_ft);
    assert.equal(await shown('told-field'), `${whole(field)} ft of 3,200 ft available: ${whole(Math.floor(3200 - t.balanced_field_length_ft))} ft to spare`);
    const takeoffLimit = Math.floor(await limit('takeoff', 'runway_length_available_ft', 3200));
    assert.equal(await shown('told-limit'), `${whole(takeoffLimit)} lb: ${whole(takeoffLimit - 135000)} lb under the 135,000 lb of this case`);
    assert.equal(await shown('told-approach'), `${Math.round(l.approach_speed_kt)} kt`);
    assert.equal(await shown('told-landing-field'), `${whole(Math.ceil(l.total_distance_ft))} ft of 1,400 ft available: ${whole(Math.floor(1400 - l.total_distance_ft))} ft to spare`);
    const landingLimit = Math.floor(await limit('landing', 'landing_distance_available_ft', 1400));
    assert.equal(await shown('told-landing-limit'), `${whole(landingLimit)} lb: ${whole(landingLimit - 135000)} lb under the 135,000 lb of this case`);
    assert.equal(await shown('told-weight'), '135,000 lb');
    assert.match(await shown('told-warnings'), /No engine-out climb at liftoff/);
    assert.equal(await h.page.getByTestId('told-card').getAttribute('data-state'), 'current');

    // A runway shorter than the balanced field: the card says how much, in words.
    await h.page.locator('#w-runway_length_available_ft').fill('2000');
    await h.page.getByTestId('run').click();
    await h.page.waitForSelector('[data-testid="told-card"][data-state="current"]');
    assert.match(await shown('told-field'), new RegExp(`of 2,000 ft available: ${whole(Math.ceil(t.balanced_field_length_ft - 2000))} ft too long$`));
    assert.match(await shown('told-warnings'), new RegExp(`The balanced field length is longer than the runway available by ${whole(Math.ceil(t.balanced_field_length_ft - 2000))} ft`));
    await h.page.waitForSelector('body[data-state="done"]');
    await sample();
  });

  test('printing gives the TOLD card alone on one page, at Letter and at A4', T, async () => {
    for (const format of ['Letter', 'A4']) {
      const pdf = await h.page.pdf({ format, printBackground: true });
      const pages = (await PDFDocument.load(pdf)).getPageCount();
      console.log(`printed TOLD card, ${format}: ${pages} page(s), ${pdf.length} bytes`);
      assert.equal(pages, 1, `${format}: ${pages} pages`);
    }
    await h.page.emulateMedia({ media: 'print' });
    try {
      assert.ok(!(await h.page.locator('#inputs').isVisible()), 'the form is not printed');
      assert.ok(await h.page.getByTestId('told-card').isVisible());
      await h.page.setViewportSize({ width: 816, height: 1056 }); // Letter at 96 px per inch
      await h.page.screenshot({ path: path.join(artifacts, 'told-card.png'), fullPage: true });
    } finally {
      await h.page.emulateMedia({ media: null }); // back to no emulation: page.pdf() prints with print media again
      await h.page.setViewportSize({ width: 1440, height: 1000 });
    }
  });
}
