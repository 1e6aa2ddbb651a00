// The HTML an Embed dialog hands out: the player's script and one <sway-player> element, with the
// scene inline (a link's payload) or as a file beside the page. Pure, so its escaping is tested.
export interface EmbedChoices {
  /** Where the built player is served from (…/player/sway-player.js). */
  scriptUrl: string;
  inline: boolean;
  /** The `#scene=…` payload (inline) or the scene file's name (file). */
  scene: string;
  autoplay: boolean;
  loop: boolean;
  controls: boolean;
  orbit: boolean;
  width: number;
  height: number;
}

const attribute = (value: string) => value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** The player element's attributes, in the snippet's order. */
export function playerAttributes(choices: EmbedChoices): [string, string][] {
  const list: [string, string][] = [choices.inline ? ['scene', choices.scene.replace(/^#scene=/, '')] : ['src', choices.scene]];
  if (choices.autoplay) list.push(['autoplay', '']);
  if (choices.loop) list.push(['loop', '']);
  if (choices.controls) list.push(['controls', '']);
  if (choices.orbit) list.push(['camera', 'orbit']);
  list.push(['style', `width: ${choices.width}px; height: ${choices.height}px`]);
  return list;
}

export function embedSnippet(choices: EmbedChoices): string {
  const attributes = playerAttributes(choices)
    .map(([name, value]) => (value === '' ? name : `${name}="${attribute(value)}"`))
    .join(' ');
  return `<script type="module" src="${attribute(choices.scriptUrl)}"></script>\n<sway-player ${attributes}></sway-player>`;
}

/** The player next to the app: dist/player/sway-player.js, served beside index.html. */
export function playerScriptUrl(pageUrl: string): string {
  return new URL('player/sway-player.js', pageUrl.replace(/#.*$/, '')).href;
}

/** The full-window player page for a scene link. */
export function viewerLink(pageUrl: string, hash: string): string {
  return new URL(`player.html${hash}`, pageUrl.replace(/#.*$/, '')).href;
}
