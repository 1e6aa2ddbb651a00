// Where the bundled models and trail textures are fetched from: next to the app's page, or (the
// player, in someone else's page) next to the player's script, which sets it.
let base: string = import.meta.env.BASE_URL;

export function setAssetBase(url: string): void {
  base = url.endsWith('/') ? url : `${url}/`;
}

export function assetUrl(path: string): string {
  return `${base}${path}`;
}
