// The height a figure's status line reserves: what the longest of its texts takes at the line's
// width, measured on a hidden copy of it (its part and font, so a page's `::part(status)`
// counts). A height set by the width, never by the text of the moment: a status that grew a
// line with each new text would shrink the canvas as the figure plays.

/** The CSS height (`"NNpx"`) the longest of `texts` needs in `status`, an element of `root`. */
export function statusHeight(root, status, texts) {
  const probe = status.cloneNode();
  Object.assign(probe.style, { position: 'absolute', visibility: 'hidden', height: 'auto', contain: 'none', width: `${status.clientWidth}px` });
  root.append(probe);
  const height = Math.max(...texts.map((t) => ((probe.textContent = t), probe.offsetHeight)));
  probe.remove();
  return `${height}px`;
}
