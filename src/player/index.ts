// The player's build entry (dist/player/sway-player.js): <sway-player> and createPlayer, with
// three inside and no React, React Flow or zustand (tests/unit/player-imports.test.ts). The bundled
// models and textures are fetched from the Sway site the script came from.
import '../zod-without-eval';
import { setAssetBase } from '../render/assets';
import { defineSwayPlayer } from './sway-player-element';

setAssetBase(new URL(/* @vite-ignore */ '../', import.meta.url).href);
defineSwayPlayer();

export { createPlayer } from './player';
export type { ContactEventDetail, Player, PlayerOptions } from './player';
export type { SceneSource } from './load-scene';
export { SwayPlayerElement } from './sway-player-element';
