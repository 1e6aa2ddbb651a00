// The player's build entry (dist/player/sway-player.js): <sway-player> and createPlayer, with
// three inside and no React, React Flow or zustand (tests/unit/player-imports.test.ts). It needs
// no other file: the bundled models are built in the page and the trail textures are inline.
import '../zod-without-eval';
import dots from '../../public/textures/trail-dots.png?inline';
import smoke from '../../public/textures/trail-smoke.png?inline';
import streaks from '../../public/textures/trail-streaks.png?inline';
import { setInlineAssets } from '../render/assets';
import { defineSwayPlayer } from './sway-player-element';

setInlineAssets({ 'textures/trail-dots.png': dots, 'textures/trail-smoke.png': smoke, 'textures/trail-streaks.png': streaks });
defineSwayPlayer();

export { createPlayer } from './player';
export type { ContactEventDetail, Player, PlayerOptions } from './player';
export type { SceneSource } from './load-scene';
export { SwayPlayerElement } from './sway-player-element';
