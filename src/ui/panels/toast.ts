// A short notice over the viewport ("Link copied …"). Ahistoric, like the timeline's status.
import { create } from 'zustand';

export interface Toast {
  id: number;
  message: string;
  tone: 'info' | 'warning';
  /** Text the user may want to copy by hand (a link the clipboard refused). */
  detail?: string;
  action?: { label: string; run: () => void };
}

interface ToastState {
  toast: Toast | null;
  show(message: string, options?: { tone?: Toast['tone']; detail?: string; action?: Toast['action']; seconds?: number }): void;
  dismiss(): void;
}

let next = 1;

export const useToast = create<ToastState>()((set, get) => ({
  toast: null,
  show(message, { tone = 'info', detail, action, seconds = 5 } = {}) {
    const toast = { id: next++, message, tone, detail, action };
    set({ toast });
    setTimeout(() => get().toast?.id === toast.id && set({ toast: null }), seconds * 1000);
  },
  dismiss() {
    set({ toast: null });
  },
}));
