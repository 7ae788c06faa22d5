// Puts markup into an element keeping the nodes that stay. The working of the formula panel is
// rewritten on every input, but from one input to the next only its numbers change: where the new
// markup has the same tags as the present one, in the same order, only the texts between them
// that differ are replaced, so the browser restyles and lays out those alone (MathML layout is
// costly). Anything else replaces the content. Markup and texts are compared as strings, without
// parsing the new markup.

/** The markup's tags and the texts between them: odd items are tags, even ones texts. */
const split = (html) => html.split(/(<[^>]*>)/);

// Made when first needed: the plot worker imports this module too, and has no document.
let decoder = null;
/** The text a piece of markup between tags stands for (its character references decoded). */
function decoded(text) {
  if (!text.includes('&')) return text;
  decoder ??= document.createElement('textarea');
  decoder.innerHTML = text;
  return decoder.value;
}

/** The element's text nodes in document order. */
function texts(el) {
  const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
  const found = [];
  while (walker.nextNode()) found.push(walker.currentNode);
  return found;
}

export function setMarkup(el, html) {
  const before = el.__markup;
  if (before?.html === html) return;
  const next = split(html);
  const same =
    before?.nodes &&
    before.parts.length === next.length &&
    before.parts.every((part, i) => (i % 2 === 1 ? part === next[i] : (part === '') === (next[i] === '')));
  if (same) {
    // The n-th non-empty text between tags is the n-th text node.
    let n = 0;
    for (let i = 0; i < next.length; i += 2) {
      if (next[i] === '') continue;
      if (before.parts[i] !== next[i]) before.nodes[n].nodeValue = decoded(next[i]);
      n += 1;
    }
  } else {
    el.innerHTML = html;
  }
  const nodes = same ? before.nodes : texts(el);
  // A text the parser did not keep as one node (none of this app's markup has one) turns the
  // next change into a full replacement.
  const kept = next.filter((part, i) => i % 2 === 0 && part !== '').length === nodes.length;
  el.__markup = { html, parts: next, nodes: kept ? nodes : null };
}
