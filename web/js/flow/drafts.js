// Answers typed into a page that is not submitted yet survive a reload in
// sessionStorage (this tab only; cleared once the server accepted the page).
// The server keeps everything else, so nothing here is authoritative.

const prefix = 'clicker:draft:';

function keyOf(phase) {
  return `${prefix}${phase.index}:${phase.id ?? ''}:${phase.attempt ?? 0}`;
}

export function loadDraft(phase) {
  try {
    const text = window.sessionStorage.getItem(keyOf(phase));
    const value = text ? JSON.parse(text) : null;
    return value && typeof value === 'object' ? value : null;
  } catch {
    return null; // storage blocked or a damaged entry: start empty
  }
}

export function saveDraft(phase, draft) {
  try {
    window.sessionStorage.setItem(keyOf(phase), JSON.stringify(draft));
  } catch {
    // Storage full or blocked: the page still works, only a reload loses the draft.
  }
}

export function clearDrafts() {
  try {
    for (let i = window.sessionStorage.length - 1; i >= 0; i -= 1) {
      const key = window.sessionStorage.key(i);
      if (key && key.startsWith(prefix)) window.sessionStorage.removeItem(key);
    }
  } catch {
    // nothing to clear
  }
}
