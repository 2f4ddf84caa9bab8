// Time on page and paste events for free-text answers (disclosed in the
// consent): the time a page was open, summed over reloads through the draft,
// and each paste's item, time and length (never the pasted text).

export class PageTimer {
  constructor(draft) {
    this.before = Number(draft?.elapsed_ms) > 0 ? Number(draft.elapsed_ms) : 0;
    this.pastes = Array.isArray(draft?.paste_events) ? draft.paste_events.slice(0, 200) : [];
    this.shown = performance.now();
  }

  elapsedMs() {
    return Math.round(this.before + performance.now() - this.shown);
  }

  watchPastes(input, item, onChange) {
    input.addEventListener('paste', (event) => {
      const text = event.clipboardData?.getData('text') ?? '';
      if (this.pastes.length < 200) {
        this.pastes.push({ item, t: this.elapsedMs(), length: text.length });
      }
      onChange?.();
    });
  }

  fields() {
    return { time_on_page_ms: this.elapsedMs(), paste_events: this.pastes };
  }
}
