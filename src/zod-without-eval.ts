// Sway's pages allow no eval (the Content-Security-Policy in vite.config.ts), so zod cannot compile
// its object parsers; saying so up front spares its probe, `new Function('')` when the first schema
// is built, which the browser refuses and reports as a policy violation. Imported before any schema.
import { z } from 'zod/mini';

z.config({ jitless: true });
