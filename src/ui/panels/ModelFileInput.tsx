import { forwardRef } from 'react';
import { addModelFile } from './add-model';

/** The hidden file input behind "Add model…": a chosen .glb or .gltf becomes a scene object. */
export const ModelFileInput = forwardRef<HTMLInputElement, { label: string }>(function ModelFileInput({ label }, ref) {
  return (
    <input
      ref={ref}
      type="file"
      accept=".glb,.gltf,model/gltf-binary,model/gltf+json"
      aria-label={label}
      hidden
      onChange={(event) => {
        const file = event.currentTarget.files?.[0];
        event.currentTarget.value = '';
        if (file) void addModelFile(file);
      }}
    />
  );
});
