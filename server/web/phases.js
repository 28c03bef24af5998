// The two phases of a run.
import { TAKEOFF, LANDING } from './fields.js';
import { clearTakeoff, clearLanding, renderTakeoff, renderLanding } from './results.js';
import { renderTakeoffChart, renderLandingChart } from './histories.js';
import { renderFar25 } from './far25.js';
import { renderRunwayReport, clearRunwayReport } from './runway-report.js';

// A phase's card: its summary, its far-25 figures and what its runway came to.
const card = (phase, renderSummary, clearSummary) => ({
  render: (resp) => {
    renderSummary(resp);
    renderFar25(phase, resp.result);
    renderRunwayReport(phase, resp);
  },
  clear: () => {
    clearSummary();
    renderFar25(phase, null);
    clearRunwayReport(phase);
  },
});

// What differs between the takeoff and the landing of each request and analysis.
export const PHASES = {
  takeoff: {
    prefix: 't', defs: TAKEOFF, rulesKey: 'takeoff_rules', chartId: 'takeoff-chart',
    ...card('takeoff', renderTakeoff, clearTakeoff), renderChart: renderTakeoffChart,
    available: 'runway_length_available_ft', distance: 'balanced_field_length_ft', next: 'next_balanced_field_length_ft',
    distanceName: 'balanced field length', availableName: 'runway length available', declaredName: 'TORA', title: 'Takeoff',
    jumpCause: 'a 1% raise of the liftoff speed, or one more balancing iteration',
  },
  landing: {
    prefix: 'l', defs: LANDING, rulesKey: 'landing_rules', chartId: 'landing-chart',
    ...card('landing', renderLanding, clearLanding), renderChart: renderLandingChart,
    available: 'landing_distance_available_ft', distance: 'total_distance_ft', next: 'next_total_distance_ft',
    distanceName: 'total landing distance', availableName: 'landing distance available', declaredName: 'LDA', title: 'Landing',
    jumpCause: 'a discrete change of the approach or touchdown',
  },
};
export const PHASE_LIST = ['takeoff', 'landing'];
