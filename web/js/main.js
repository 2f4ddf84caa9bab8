// The participant page: the study shell runs the whole flow, from the
// landing link's query to the completion (web/js/flow/shell.js).
import { Shell } from './flow/shell.js';

const shell = new Shell({ root: document.getElementById('flow-root'), title: document.getElementById('title') });
shell.start(window.location.search.replace(/^\?/, ''));
