// The shell's wording comes from the study's "strings" (study.json). The
// keys below are optional in a study; these are their generic fall-backs
// (docs/STUDY_FORMAT.md, "strings"). Every other key is required by
// `clicker check`; a missing one shows as empty text.

const fallbacks = {
  back: 'Back',
  next: 'Next',
  optional: '(optional)',
  link_refused: 'This study link cannot be used. Please open the link from the study page again.',
  no_participant: 'Your session was not found. Please open the study link again.',
  plate_of: '{n} of {count}',
  exclusive_choice: '"{option}" cannot be chosen together with other answers.',
  copy_code: 'Copy the code',
  code_copied: 'The code is copied.',
  swatch_name: 'Colour square {n} of {count}',
  // The server's refusal of an answer to a question its show_if hid (the page never sends one).
  not_asked: 'This question was not asked: please leave it empty.',
  // Required keys, used here only before any wording arrived (a network failure on the first load).
  loading: 'Loading…',
  save_failed: 'The connection failed. Please check your connection and try again.',
  retry: 'Try again',
};

export function makeStrings(strings) {
  const table = strings && typeof strings === 'object' ? strings : {};
  return (key) => {
    const value = table[key];
    if (typeof value === 'string' && value !== '') return value;
    return fallbacks[key] ?? '';
  };
}
