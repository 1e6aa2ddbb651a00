// The Embed dialog's HTML (ui/export/embed-snippet.ts): what a person pastes into their page.
import { describe, expect, it } from 'vitest';
import { embedSnippet, playerAttributes, playerScriptUrl, viewerLink, type EmbedChoices } from '../../src/ui/export/embed-snippet';

const choices: EmbedChoices = {
  scriptUrl: 'https://sway.example/app/player/sway-player.js',
  inline: true,
  scene: '#scene=eNqrVkrOz0vLTE8tUrJSMjIwNFSqBQA7bQXO',
  autoplay: true,
  loop: false,
  controls: true,
  orbit: false,
  width: 640,
  height: 360,
};

describe('embedSnippet', () => {
  it('is the player script and one element with the link payload inline (no "#scene=")', () => {
    expect(embedSnippet(choices)).toBe(
      '<script type="module" src="https://sway.example/app/player/sway-player.js"></script>\n' +
        '<sway-player scene="eNqrVkrOz0vLTE8tUrJSMjIwNFSqBQA7bQXO" autoplay controls style="width: 640px; height: 360px"></sway-player>',
    );
  });

  it('names the file for a scene kept beside the page, and escapes it as an attribute', () => {
    const html = embedSnippet({ ...choices, inline: false, scene: 'Tom & "Jerry" <1>.sway.json', orbit: true, loop: true });
    expect(html).toContain('<sway-player src="Tom &amp; &quot;Jerry&quot; &lt;1>.sway.json" autoplay loop controls camera="orbit" style=');
    // Whatever the name, the attribute cannot end early: no bare quote inside it.
    const value = /src="([^"]*)"/g.exec(html.split('\n')[1]!)![1]!;
    expect(value).not.toContain('"');
  });

  it('lists a flag only when chosen', () => {
    const names = playerAttributes({ ...choices, autoplay: false, controls: false }).map(([name]) => name);
    expect(names).toEqual(['scene', 'style']);
  });
});

describe('where the player and the viewer are', () => {
  it('finds the player next to the app, whatever the page and its fragment', () => {
    expect(playerScriptUrl('https://sway.example/app/index.html#scene=abc')).toBe('https://sway.example/app/player/sway-player.js');
    expect(playerScriptUrl('https://sway.example/app/')).toBe('https://sway.example/app/player/sway-player.js');
  });

  it('opens a scene full-window in player.html', () => {
    expect(viewerLink('https://sway.example/app/#old', '#scene=xyz')).toBe('https://sway.example/app/player.html#scene=xyz');
  });
});
