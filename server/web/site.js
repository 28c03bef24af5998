// The case's site into `conditions`: the runway's pressure altitude (given,
// or from the field elevation and its altimeter setting), the wind (a
// headwind component, or a reported wind on the runway heading) and the
// runway (its declared distances, slope and surface report). `num(id)`
// reads one number field (undefined when empty).

const DISTANCES = ['takeoff_run_available_ft', 'clearway_ft', 'stopway_ft', 'landing_distance_available_ft'];

// An object of the entries that have a value, or undefined when none has.
function given(entries) {
  const o = Object.fromEntries(entries.filter(([, v]) => v !== undefined));
  return Object.keys(o).length ? o : undefined;
}

// The surface report: none (the rules' friction), a condition, or a reading.
function readSurface(src, num) {
  const choice = src.value('r-surface') || 'rules';
  if (choice === 'rules') return undefined;
  if (choice === 'dry' || choice === 'wet') return { condition: choice };
  return { [choice]: num(`r-${choice}`) };
}

export function readSite(src, num) {
  const field = src.value('c-altitude_source') === 'field';
  const reported = src.value('c-wind_kind') === 'reported';
  const runway = given([
    ['heading_deg', reported ? num('c-heading_deg') : undefined],
    ['slope_percent', num('r-slope_percent')],
    ['distances', given(DISTANCES.map((key) => [key, num(`r-${key}`)]))],
    ['surface', readSurface(src, num)],
  ]);
  return given([
    ['runway_altitude_ft', field ? undefined : num('c-runway_altitude_ft')],
    ['field', field ? { elevation_ft: num('c-field_elevation_ft'), altimeter_setting: num('c-altimeter_setting') } : undefined],
    ['headwind_kt', reported ? undefined : num('c-headwind_kt')],
    ['wind', reported ? given([['from_deg', num('c-wind_from_deg')], ['speed_kt', num('c-wind_speed_kt')], ['gust_kt', num('c-wind_gust_kt')]]) : undefined],
    ['runway', runway],
  ]) || {};
}
