// player.html: a shared #scene= link played full-window, without the editor, with "Open in Sway"
// to edit it. The page is part of the app's build; it plays with the same element the embed uses.
import '../zod-without-eval';
import { isSceneHash } from '../io/share-link';
import { defineSwayPlayer, type SwayPlayerElement } from './sway-player-element';

defineSwayPlayer();

const stage = document.getElementById('stage')!;
const open = document.getElementById('open-in-sway') as HTMLAnchorElement;
const title = document.getElementById('title')!;
const hash = location.hash;

if (isSceneHash(hash)) {
  open.href = `./${hash}`;
  const player = document.createElement('sway-player') as SwayPlayerElement;
  player.setAttribute('scene', hash);
  for (const flag of ['autoplay', 'loop', 'controls']) player.setAttribute(flag, '');
  player.setAttribute('camera', 'orbit');
  player.addEventListener('ready', () => {
    const name = player.player?.document?.name;
    if (name) {
      title.textContent = name;
      document.title = `${name} · Sway player`;
    }
  });
  stage.append(player);
} else {
  const note = document.createElement('p');
  note.className = 'missing';
  note.textContent = 'This page plays a Sway scene from a link ending in #scene=…; this address has none.';
  stage.append(note);
}
