// Where the trail textures (and the editor's bundled models) are fetched from: next to the app's
// page; the player carries its textures inline instead, as data: URLs (setInlineAssets).
let base: string = import.meta.env.BASE_URL;
let inline: Readonly<Record<string, string>> = {};

export function setAssetBase(url: string): void {
  base = url.endsWith('/') ? url : `${url}/`;
}

/** Assets by path (`textures/trail-dots.png`) that need no request. */
export function setInlineAssets(assets: Readonly<Record<string, string>>): void {
  inline = assets;
}

export function assetUrl(path: string): string {
  return inline[path] ?? `${base}${path}`;
}
