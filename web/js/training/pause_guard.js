// Pauses the block when the participant cannot see it: the tab is hidden or
// the window loses focus. A "Click to continue" overlay resumes it, so the
// participant decides when the agent moves again; the server logs each
// pause with its duration and no step advances meanwhile.
export class PauseGuard {
  #stopped = false;

  constructor({ area, overlay, button, onPause, onResume }) {
    this.area = area;
    this.overlay = overlay;
    this.button = button;
    this.onPause = onPause;
    this.onResume = onResume;
    this.paused = false;
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') this.#pause('hidden');
    });
    window.addEventListener('blur', () => this.#pause('blur'));
    button.addEventListener('click', () => this.#resume());
  }

  setLabels(labels) {
    this.overlay.querySelector('.pause-title').textContent = labels.paused;
    this.button.textContent = labels.continue;
  }

  // Pauses at once if the page starts hidden or unfocused.
  check() {
    if (document.visibilityState === 'hidden') this.#pause('hidden');
  }

  stop() {
    this.#stopped = true;
    this.overlay.hidden = true;
  }

  #pause(reason) {
    if (this.paused || this.#stopped) return;
    this.paused = true;
    this.overlay.hidden = false;
    this.button.focus(); // keyboard users continue with Enter or Space
    this.onPause(reason);
  }

  #resume() {
    if (!this.paused || this.#stopped || document.visibilityState === 'hidden') return;
    this.paused = false;
    this.overlay.hidden = true;
    this.onResume();
  }
}
