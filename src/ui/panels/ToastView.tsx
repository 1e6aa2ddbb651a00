import { useToast } from './toast';

export function ToastView() {
  const toast = useToast((state) => state.toast);
  if (!toast) return null;
  return (
    <div className={`toast ${toast.tone}`} role="status" aria-live="polite">
      <span>{toast.message}</span>
      {toast.detail && <input readOnly aria-label="Link" value={toast.detail} onFocus={(event) => event.currentTarget.select()} />}
      {toast.action && (
        <button type="button" onClick={() => { toast.action!.run(); useToast.getState().dismiss(); }}>{toast.action.label}</button>
      )}
      <button type="button" aria-label="Close notice" onClick={() => useToast.getState().dismiss()}>×</button>
    </div>
  );
}
