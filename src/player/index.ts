// The player's build entry (dist/player/sway-player.js): <sway-player> and createPlayer, with
// three inside and no React, React Flow or zustand (tests/unit/player-imports.test.ts). It needs
// no other file: the bundled models and the trail textures are built in the page.
import '../zod-without-eval';
import { defineSwayPlayer } from './sway-player-element';

defineSwayPlayer();

export { createPlayer } from './player';
export type { ContactEventDetail, Player, PlayerOptions } from './player';
export type { SceneSource } from './load-scene';
export { SwayPlayerElement } from './sway-player-element';
