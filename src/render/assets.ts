// Where the editor's bundled models are fetched from: next to the app's page.
export function assetUrl(path: string): string {
  return `${import.meta.env.BASE_URL}${path}`;
}
