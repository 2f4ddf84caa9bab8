// The participant shell: starts or resumes the participant from the landing
// query (POST /api/participants), then shows the current phase of the View
// the server answers, and after every accepted submission the View that
// came back with it. The server keeps all state, so a reload or a reopened
// tab lands on the same phase (docs/PARTICIPANT_API.md).
//
// One module per phase type; each exports render(ctx) and builds its page
// in ctx.root. ctx: {root, view, phase, t (wording), submit(body), refresh()}.
// submit resolves with {done: true} once the server accepted the phase and
// the next page is shown, {errors: [{item, message}]} for a 422, or
// {failed: true} when the save did not go through. Other helpers plug
// further types in with registerPhaseModule.
import { startParticipant, currentFlow, submitPhase } from './api.js';
import { clearDrafts } from './drafts.js';
import { el } from './dom.js';
import { makeStrings } from './strings.js';
import * as consent from './consent.js';
import * as colourVision from './colour_vision.js';
import * as survey from './survey.js';
import * as instructions from './instructions.js';
import * as prompt from './prompt.js';
import { blockPhaseModule } from './block_phase.js';
import { runTrainingPhase } from '../training/training_phase.js';
import { runPracticePhase } from '../practice/practice_phase.js';
import * as outcome from './outcome.js';

const training = blockPhaseModule(runTrainingPhase, 'training');
const practice = blockPhaseModule(runPracticePhase, 'practice');

export const phaseModules = {
  consent,
  colour_vision: colourVision,
  survey,
  instructions,
  prompt,
  // Training-type phases run over the WebSocket session; Raza's practice
  // phases over the practice API.
  training,
  tutorial: training,
  verification: training,
  practice_control: practice,
  practice_feedback: practice,
  completion: outcome,
  outcome,
};

export function registerPhaseModule(type, module) {
  phaseModules[type] = module;
}

export class Shell {
  constructor({ root, title }) {
    this.root = root;
    this.title = title;
    this.t = makeStrings({});
    this.shownKey = null;
  }

  async start(query) {
    this.showLoading();
    const answer = await startParticipant(query);
    this.useStudy(answer.body);
    if (answer.status === 200 && answer.body.preview) return this.showMessage('preview', this.t('preview_notice'));
    if (answer.status === 200 && answer.body.view) return this.show(answer.body.view);
    if (answer.status === 400) return this.showMessage('link-refused', this.t('link_refused'));
    return this.showMessage('start-failed', this.t('save_failed'), () => this.start(query));
  }

  async refresh() {
    const answer = await currentFlow();
    this.useStudy(answer.body);
    if (answer.status === 200) return this.show(answer.body);
    if (answer.status === 401) return this.showMessage('no-participant', this.t('no_participant'));
    return this.showMessage('load-failed', this.t('save_failed'), () => this.refresh());
  }

  // Error answers carry the study's title and wording too.
  useStudy(body) {
    const view = body?.view ?? body;
    if (view?.strings) this.t = makeStrings(view.strings);
    const title = view?.study?.title;
    if (title) {
      this.title.textContent = title;
      document.title = title;
    }
  }

  show(view) {
    this.useStudy(view);
    // A researcher's preview (POST /api/researcher/preview) says so on every page.
    document.getElementById('preview-banner').hidden = !view.researcher_preview;
    const phase = view.phase;
    if (!phase) return this.showMessage('no-phase', this.t('no_participant'));
    const key = `${phase.index}:${phase.type}:${phase.attempt ?? 0}`;
    // A draft belongs to the page being filled; moving on drops it (a reload,
    // with no page shown yet, keeps it).
    if (this.shownKey !== null && key !== this.shownKey) clearDrafts();
    this.shownKey = key;
    const module = phaseModules[phase.type];
    document.body.dataset.phase = phase.type;
    document.body.dataset.phaseIndex = String(phase.index);
    if (!module) return this.showMessage('unknown-phase', this.t('training_unavailable'), () => this.refresh());
    const ctx = {
      root: this.root,
      view,
      phase,
      t: this.t,
      submit: (body) => this.submit(phase, body),
      refresh: () => this.refresh(),
    };
    this.root.replaceChildren();
    module.render(ctx);
    // Start keyboard and screen-reader users at the new page's title.
    this.root.querySelector('#phase-title')?.focus();
    window.scrollTo(0, 0);
    return undefined;
  }

  async submit(phase, body) {
    const answer = await submitPhase(phase.index, { ...body, attempt: phase.attempt ?? 0 });
    if (answer.status === 200 && answer.body.view) {
      this.show(answer.body.view);
      return { done: true };
    }
    if (answer.status === 422) return { errors: Array.isArray(answer.body.errors) ? answer.body.errors : [] };
    if (answer.status === 409 && answer.body.view) {
      this.show(answer.body.view); // another tab moved on: follow the server
      return { done: true };
    }
    if (answer.status === 401) {
      this.showMessage('no-participant', this.t('no_participant'));
      return { done: true };
    }
    return { failed: true };
  }

  showLoading() {
    this.root.replaceChildren(el('p', { class: 'loading', role: 'status', text: this.t('loading') }));
  }

  // A page with one message (and a retry button when `retry` is given).
  showMessage(kind, text, retry) {
    document.body.dataset.phase = kind;
    const heading = el('h1', { class: 'phase-title', id: 'phase-title', tabindex: '-1', text });
    const section = el('section', { class: `phase message message-${kind}`, 'aria-labelledby': 'phase-title' }, heading);
    if (retry) {
      const button = el('button', { type: 'button', class: 'primary', text: this.t('retry') });
      button.addEventListener('click', () => { this.showLoading(); retry(); });
      section.append(button);
    }
    this.root.replaceChildren(section);
    heading.focus();
  }
}
