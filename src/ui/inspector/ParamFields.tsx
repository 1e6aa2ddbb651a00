// The inspector's controls. Each has visible label text tied to its input, so every input is
// reachable by its label; errors sit right below the field as an alert.
import { useEffect, useId, useRef, type ReactNode } from 'react';
import type { SceneDoc, Vec3 } from '../../engine/schema';
import { useScene } from '../../store/scene-store';
import type { Range } from '../fields/ranges';
import { MIXED, useNumberEntry, type CommitNumber } from '../fields/useNumberEntry';

function FieldError({ id, message }: { id: string; message: string | null }) {
  if (!message) return null;
  return (
    <p id={id} className="field-error" role="alert">
      {message}
    </p>
  );
}

function Unit({ unit }: { unit?: string | undefined }) {
  return unit ? <span className="unit" aria-hidden="true">{unit}</span> : null;
}

interface NumberFieldProps {
  label: string;
  value: number;
  range: Range;
  unit?: string;
  mixed?: boolean;
  onCommit: CommitNumber;
}

export function NumberField({ label, value, range, unit, mixed, onCommit }: NumberFieldProps) {
  const id = useId();
  const { error, inputProps } = useNumberEntry(value, range, onCommit, mixed);
  return (
    <div className="field">
      <label htmlFor={id}>{label}</label>
      <span className="entry">
        <input id={id} className="number" {...inputProps} aria-describedby={error ? `${id}-error` : undefined} />
        <Unit unit={unit} />
      </span>
      <FieldError id={`${id}-error`} message={error} />
    </div>
  );
}

const AXIS_NAMES = ['X', 'Y', 'Z'] as const;

interface Vec3FieldProps {
  label: string;
  value: Vec3;
  range: Range;
  unit?: string;
  /** Per component: whether the edited clips differ there. */
  mixed?: readonly [boolean, boolean, boolean];
  /** Sets one component (each edited clip keeps its other two)… */
  onCommitAxis?(axis: number, component: number): void;
  /** …or the whole vector, for a single value (a path's position). */
  onCommit?(value: Vec3): void;
}

/** Three typed entries labelled e.g. "End Scale X"; their errors go below the row. */
export function Vec3Field({ label, value, range, unit, mixed, onCommitAxis, onCommit }: Vec3FieldProps) {
  const id = useId();
  const commitAxis = (axis: number) => (component: number) => {
    if (onCommitAxis) return onCommitAxis(axis, component);
    const next = [...value] as Vec3;
    next[axis] = component;
    onCommit?.(next);
  };
  const entries = [
    useNumberEntry(value[0], range, commitAxis(0), mixed?.[0]),
    useNumberEntry(value[1], range, commitAxis(1), mixed?.[1]),
    useNumberEntry(value[2], range, commitAxis(2), mixed?.[2]),
  ];
  return (
    <fieldset className="field vec3">
      <legend>
        {label}
        {unit ? <span className="unit"> ({unit})</span> : null}
      </legend>
      <div className="vec3-row">
        {entries.map(({ error, inputProps }, axis) => (
          <label key={axis} className="axis">
            <span aria-hidden="true">{AXIS_NAMES[axis]}</span>
            <input
              className="number"
              {...inputProps}
              aria-label={`${label} ${AXIS_NAMES[axis]}`}
              aria-describedby={error ? `${id}-error-${axis}` : undefined}
            />
          </label>
        ))}
      </div>
      {entries.map(({ error }, axis) => (
        <FieldError key={axis} id={`${id}-error-${axis}`} message={error} />
      ))}
    </fieldset>
  );
}

interface SliderFieldProps {
  label: string;
  value: number;
  range: Range;
  step: number;
  unit?: string;
  mixed?: boolean;
  /** The undo step's name; "change <label>" by default. */
  stepLabel?: string;
  /** The document with the value set; previewed while dragging, applied once on release. */
  edit(doc: SceneDoc, value: number): SceneDoc;
}

/**
 * A slider with a typed entry beside it. A drag is one undo step that previews live; a key press
 * on the slider is a step of its own. The visible label names the typed entry; the slider is
 * named by its title so that a label lookup finds one input.
 */
export function SliderField({ label, value, range, step, unit, mixed, stepLabel = `change ${label}`, edit }: SliderFieldProps) {
  const id = useId();
  const dragging = useRef(false);
  const { error, inputProps } = useNumberEntry(value, range, (v) => useScene.getState().apply((doc) => edit(doc, v), stepLabel), mixed);

  // Stable, so the window listeners can be removed again.
  const endDrag = useRef(() => {
    window.removeEventListener('pointerup', endDrag.current);
    window.removeEventListener('pointercancel', endDrag.current);
    if (!dragging.current) return;
    dragging.current = false;
    useScene.getState().commitGesture();
  });
  const startDrag = () => {
    dragging.current = true;
    useScene.getState().beginGesture(stepLabel);
    // The release can happen outside the slider.
    window.addEventListener('pointerup', endDrag.current);
    window.addEventListener('pointercancel', endDrag.current);
  };
  useEffect(() => () => endDrag.current(), []);
  const onSlide = (v: number) => {
    const store = useScene.getState();
    if (dragging.current) store.preview((doc) => edit(doc, v));
    else store.apply((doc) => edit(doc, v), stepLabel);
  };

  return (
    <div className="field slider-field">
      <label htmlFor={id}>{label}</label>
      <span className="entry">
        <input
          type="range"
          // Its own name (the label belongs to the number beside it), with the visible label in it.
          aria-label={`${label} slider`}
          title={label}
          min={range.min}
          max={range.max}
          step={step}
          value={value}
          className={mixed ? 'mixed' : undefined}
          onPointerDown={startDrag}
          onChange={(event) => onSlide(Number(event.currentTarget.value))}
        />
        <input id={id} className="number" {...inputProps} aria-describedby={error ? `${id}-error` : undefined} />
        <Unit unit={unit} />
      </span>
      <FieldError id={`${id}-error`} message={error} />
    </div>
  );
}

export interface Option<T extends string> {
  value: T;
  label: string;
}

interface SelectFieldProps<T extends string> {
  label: string;
  value: T;
  options: readonly Option<T>[];
  disabled?: boolean;
  mixed?: boolean;
  onChange(value: T): void;
}

const MIXED_OPTION = '\u0000mixed';

export function SelectField<T extends string>({ label, value, options, disabled, mixed, onChange }: SelectFieldProps<T>) {
  const id = useId();
  const known = options.some((o) => o.value === value);
  return (
    <div className="field">
      <label htmlFor={id}>{label}</label>
      <select id={id} value={mixed ? MIXED_OPTION : value} disabled={disabled} onChange={(event) => onChange(event.currentTarget.value as T)}>
        {mixed && <option value={MIXED_OPTION} disabled>{MIXED}</option>}
        {!mixed && !known && <option value={value} disabled>(missing)</option>}
        {options.map((o) => (
          <option key={o.value} value={o.value}>
            {o.label}
          </option>
        ))}
      </select>
    </div>
  );
}

export function CheckboxField({ label, checked, mixed, onChange }: { label: string; checked: boolean; mixed?: boolean; onChange(checked: boolean): void }) {
  return (
    <label className="field checkbox">
      <input
        type="checkbox"
        checked={checked && !mixed}
        aria-checked={mixed ? 'mixed' : undefined}
        ref={(input) => {
          if (input) input.indeterminate = Boolean(mixed);
        }}
        onChange={(event) => onChange(event.currentTarget.checked)}
      />
      {label}
    </label>
  );
}

export function Section({ title, children }: { title: string; children: ReactNode }) {
  const id = useId();
  return (
    <section className="inspector-section" aria-labelledby={id}>
      <h3 id={id}>{title}</h3>
      {children}
    </section>
  );
}

/**
 * A colour picker: picking previews live and is one undo step, ended by the native change event
 * (React's onChange is the input event) or by leaving the field.
 */
export function ColorField({ label, value, mixed, edit }: { label: string; value: string; mixed?: boolean; edit(doc: SceneDoc, value: string): SceneDoc }) {
  const id = useId();
  const picking = useRef(false);
  const finish = () => {
    if (!picking.current) return;
    picking.current = false;
    useScene.getState().commitGesture();
  };
  return (
    <div className="field">
      <label htmlFor={id}>{label}</label>
      <span className="entry">
        <input
          id={id}
          type="color"
          value={value}
          onChange={(event) => {
            const color = event.currentTarget.value;
            const store = useScene.getState();
            if (!picking.current) {
              picking.current = true;
              store.beginGesture(`change ${label}`);
            }
            store.preview((doc) => edit(doc, color));
          }}
          ref={(input) => {
            input?.addEventListener('change', finish);
            return () => input?.removeEventListener('change', finish);
          }}
          onBlur={finish}
        />
        <code className="colour-value">{mixed ? MIXED : value}</code>
      </span>
    </div>
  );
}
