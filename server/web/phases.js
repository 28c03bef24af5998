// The two phases of a run.
import { TAKEOFF, LANDING } from './fields.js';
import { clearTakeoff, clearLanding, renderTakeoff, renderLanding } from './results.js';
import { renderTakeoffChart, renderLandingChart } from './histories.js';

// What differs between the takeoff and the landing of each request and analysis.
export const PHASES = {
  takeoff: {
    prefix: 't', defs: TAKEOFF, rulesKey: 'takeoff_rules', chartId: 'takeoff-chart',
    render: renderTakeoff, renderChart: renderTakeoffChart, clear: clearTakeoff,
    available: 'runway_length_available_ft', distance: 'balanced_field_length_ft', next: 'next_balanced_field_length_ft',
    distanceName: 'balanced field length', availableName: 'runway length available', title: 'Takeoff',
    jumpCause: 'a 1% raise of the liftoff speed, or one more balancing iteration',
  },
  landing: {
    prefix: 'l', defs: LANDING, rulesKey: 'landing_rules', chartId: 'landing-chart',
    render: renderLanding, renderChart: renderLandingChart, clear: clearLanding,
    available: 'landing_distance_available_ft', distance: 'total_distance_ft', next: 'next_total_distance_ft',
    distanceName: 'total landing distance', availableName: 'landing distance available', title: 'Landing',
    jumpCause: 'a discrete change of the approach or touchdown',
  },
};
export const PHASE_LIST = ['takeoff', 'landing'];
