// The entry points the pages call: fuzzyforce.run(data), fuzzyforce.report(data),
// fuzzyforce.sweep(data) (view/html.hpp writes the call).
import { run } from './run.js';
import { report, sweep } from './report.js';

window.fuzzyforce = { run, report, sweep };
