// Add model: a .glb/.gltf from a file chooser or a drop becomes a scene object with its own
// lattice. The file is checked (size, glTF, mesh limits) before anything changes; on any error
// the scene stays and the load report says why. The glTF reader loads with the first model added.
import { addCustomObject } from '../../store/model-edits';
import { describeModelFailure } from '../../io/model-errors';
import { putModel, sha256Hex } from '../../io/model-store';
import { useScene } from '../../store/scene-store';
import { useUi } from '../../store/ui-store';
import { rememberCustomModel } from '../../render/custom-models';
import { useToast } from './toast';

export const isModelFile = (file: File) => /\.(glb|gltf)$/i.test(file.name);

export async function addModelFile(file: File): Promise<boolean> {
  const refuse = (error: string) => {
    useScene.setState({ loadReport: { source: file.name, errors: [error], warnings: [] } });
    return false;
  };
  const { customModelOf, MAX_MODEL_BYTES, parseModel } = await import('../../io/model-import');
  if (file.size > MAX_MODEL_BYTES) {
    return refuse(`(model): is ${(file.size / 1048576).toFixed(1)} MB, more than the ${MAX_MODEL_BYTES / 1048576} MB a model may be`);
  }
  let bytes: ArrayBuffer;
  try {
    bytes = await file.arrayBuffer();
  } catch (error) {
    return refuse(`(model): could not be read (${String(error)})`);
  }
  let model;
  try {
    model = await parseModel(bytes, file.name);
  } catch (error) {
    return refuse(describeModelFailure(error, file.name));
  }
  const hash = await sha256Hex(bytes);
  try {
    await putModel({ hash, file: file.name, bytes });
  } catch (error) {
    // The object still works in this tab; it will be a placeholder after a reload.
    useToast.getState().show(`“${file.name}” could not be kept in this browser (${String(error)}); it will show as a box after a reload.`, { tone: 'warning', seconds: 10 });
  }
  rememberCustomModel(hash, model);
  const stem = file.name.replace(/\.(glb|gltf)$/i, '').replace(/[_-]+/g, ' ').trim();
  let objectId: string | null = null;
  useScene.getState().apply((doc) => {
    const result = addCustomObject(doc, customModelOf(hash, file.name, model), stem.charAt(0).toUpperCase() + stem.slice(1));
    objectId = result.objectId;
    return result.doc;
  }, 'add model');
  if (!objectId) return refuse('(model): the scene already has as many objects as it may');
  useUi.getState().selectObject(objectId);
  useToast.getState().show(`Added “${file.name}” as a new object.`);
  return true;
}
