// Why a model could not be read, in words: three's GLTFLoader and the engine below it fail with
// their own text ("Invalid typed array length: 6442450944", "Cannot read properties of undefined"),
// which names neither the file nor anything the person who made it can change.

export class ModelError extends Error {}

/**
 * V8 says "Invalid typed array length: n" both for an array too large to allocate and for a view
 * that runs past its buffer; past this many elements it is the first.
 */
const UNALLOCATABLE_LENGTH = 2 ** 28;
const asksTooMuch = (e: Error) =>
  /array buffer allocation|allocation failed|out of memory|invalid array buffer length/i.test(e.message) ||
  Number(/typed array length: (\d+)/i.exec(e.message)?.[1] ?? 0) >= UNALLOCATABLE_LENGTH;

/** A worded reason for each known low-level failure; the first that matches is used. */
const REASONS: readonly [test: (error: Error) => boolean, reason: string][] = [
  [(e) => e instanceof RangeError && asksTooMuch(e), 'its accessors ask for more memory than a model may use'],
  [(e) => e instanceof RangeError && /call stack/i.test(e.message), 'it nests its parts too deep to read'],
  [(e) => e instanceof RangeError, 'its accessors or buffer views do not fit inside their buffers'],
  [(e) => e instanceof SyntaxError, 'it is not valid JSON'],
  [(e) => e instanceof TypeError, 'it refers to parts it does not have, or has parts of the wrong kind'],
  [(e) => /Unsupported asset|Legacy binary/i.test(e.message), 'it is glTF 1.0 or older; Sway reads glTF 2.0'],
  [(e) => /DRACOLoader/i.test(e.message), 'its meshes use Draco compression, which Sway does not read'],
  [(e) => /MeshoptDecoder/i.test(e.message), 'its meshes use meshopt compression, which Sway does not read'],
  [(e) => /KTX2/i.test(e.message), 'its textures are KTX2, which Sway does not read'],
  [(e) => /glTF-Binary header|JSON content not found/i.test(e.message), 'its binary container is damaged'],
  [(e) => /Primitive mode unsupported/i.test(e.message), 'it draws with a primitive mode Sway does not read'],
  [(e) => /texture|image/i.test(e.message), 'one of its textures could not be read'],
  [(e) => /buffer/i.test(e.message), 'one of its buffers could not be read'],
];

/**
 * The message for a model that failed with `error`, naming the file: a ModelError's own message,
 * a worded reason for a known failure, or a worded sentence with the original in parentheses.
 */
export function describeModelFailure(error: unknown, file: string): string {
  if (error instanceof ModelError) return error.message;
  const failure = error instanceof Error ? error : new Error(String(error));
  const reason = REASONS.find(([test]) => test(failure))?.[1];
  const detail = reason ?? `Sway hit a problem it does not know (${failure.message || failure.name})`;
  return `(model): “${file}” could not be read as glTF: ${detail}`;
}
