// A render error in one panel shows a message in that panel, with Reload and Save file, instead of
// a blank page: the document lives in the store, outside every panel, so it is still there to save.
import { Component, type ErrorInfo, type ReactNode } from 'react';
import { downloadScene } from '../io/files';
import { useScene } from '../store/scene-store';

interface Props {
  /** The panel's name as the user knows it ("timeline"). */
  name: string;
  children: ReactNode;
}

export class PanelBoundary extends Component<Props, { error: Error | null }> {
  state: { error: Error | null } = { error: null };

  static getDerivedStateFromError(error: unknown) {
    return { error: error instanceof Error ? error : new Error(String(error)) };
  }

  componentDidCatch(error: Error, info: ErrorInfo) {
    console.error(`Sway: the ${this.props.name} stopped`, error, info.componentStack);
  }

  render() {
    const { error } = this.state;
    if (!error) return this.props.children;
    const { name } = this.props;
    return (
      <section className="panel-error" role="alert" aria-label={`The ${name} stopped`}>
        <p>
          <strong>The {name} hit a problem and stopped.</strong> Your scene is not lost: it is still in this tab and autosaved. Save file keeps a copy; Reload starts the
          app again on it.
        </p>
        <p><code>{error.message.slice(0, 300)}</code></p>
        <div className="actions">
          <button type="button" onClick={() => this.setState({ error: null })}>Try again</button>
          <button type="button" onClick={() => downloadScene(useScene.getState().doc)}>Save file</button>
          <button type="button" onClick={() => location.reload()}>Reload</button>
        </div>
      </section>
    );
  }
}
