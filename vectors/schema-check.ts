/**
 * A JSON Schema (draft 2020-12) validator for exactly the keywords vectors/schema.json uses.
 * An unknown keyword is an error, so the schema cannot silently outgrow the checker.
 */

type Schema = { [k: string]: unknown };

const ANNOTATIONS = new Set(['$schema', '$id', 'title', 'description']);
const KEYWORDS = new Set([
  '$ref',
  '$defs',
  'type',
  'const',
  'enum',
  'anyOf',
  'oneOf',
  'required',
  'properties',
  'additionalProperties',
  'items',
  'prefixItems',
  'minItems',
  'maxItems',
  'minimum',
  'pattern',
  'minLength',
]);

function typeOf(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'array';
  return typeof v;
}

function deepEqual(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** Errors of `value` against `schema` (empty when valid); paths like `/cases/3/expected/t`. */
export function validate(
  value: unknown,
  schema: Schema,
  root: Schema = schema,
  path = '',
): string[] {
  const errors: string[] = [];
  const err = (msg: string): void => {
    errors.push(`${path || '/'}: ${msg}`);
  };
  for (const k of Object.keys(schema)) {
    if (!KEYWORDS.has(k) && !ANNOTATIONS.has(k))
      throw new Error(`schema-check: unsupported keyword ${k}`);
  }
  if (typeof schema.$ref === 'string') {
    const m = /^#\/\$defs\/(.+)$/.exec(schema.$ref);
    const defs = root.$defs as { [k: string]: Schema } | undefined;
    if (!m || !defs?.[m[1]!]) throw new Error(`schema-check: unresolvable $ref ${schema.$ref}`);
    errors.push(...validate(value, defs[m[1]!]!, root, path));
  }
  if (typeof schema.type === 'string') {
    const t = typeOf(value);
    const ok = schema.type === 'integer' ? Number.isInteger(value) : t === schema.type;
    if (!ok) {
      err(`expected ${schema.type}, got ${t}`);
      return errors;
    }
  }
  if ('const' in schema && !deepEqual(value, schema.const)) {
    err(`expected ${JSON.stringify(schema.const)}`);
  }
  if (Array.isArray(schema.enum) && !schema.enum.some((e) => deepEqual(e, value))) {
    err(`expected one of ${JSON.stringify(schema.enum)}, got ${JSON.stringify(value)}`);
  }
  if (Array.isArray(schema.anyOf)) {
    const ok = (schema.anyOf as Schema[]).some((s) => validate(value, s, root, path).length === 0);
    if (!ok) err('matches none of anyOf');
  }
  if (Array.isArray(schema.oneOf)) {
    const n = (schema.oneOf as Schema[]).filter(
      (s) => validate(value, s, root, path).length === 0,
    ).length;
    if (n !== 1) err(`matches ${n} of oneOf (exactly 1 required)`);
  }
  if (typeof value === 'number') {
    if (typeof schema.minimum === 'number' && !(value >= schema.minimum)) {
      err(`${value} < minimum ${schema.minimum}`);
    }
  }
  if (typeof value === 'string') {
    if (typeof schema.minLength === 'number' && value.length < schema.minLength)
      err('string too short');
    if (typeof schema.pattern === 'string' && !new RegExp(schema.pattern, 'u').test(value)) {
      err(`"${value}" does not match ${schema.pattern}`);
    }
  }
  if (Array.isArray(value)) {
    if (typeof schema.minItems === 'number' && value.length < schema.minItems) err('too few items');
    if (typeof schema.maxItems === 'number' && value.length > schema.maxItems)
      err('too many items');
    const prefix = (schema.prefixItems as Schema[] | undefined) ?? [];
    value.forEach((item, i) => {
      const s = i < prefix.length ? prefix[i] : (schema.items as Schema | undefined);
      if (s) errors.push(...validate(item, s, root, `${path}/${i}`));
    });
  }
  if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
    const obj = value as { [k: string]: unknown };
    for (const k of (schema.required as string[] | undefined) ?? []) {
      if (!(k in obj)) err(`missing required property "${k}"`);
    }
    const props = (schema.properties as { [k: string]: Schema } | undefined) ?? {};
    for (const [k, v] of Object.entries(obj)) {
      if (props[k]) errors.push(...validate(v, props[k], root, `${path}/${k}`));
      else if (schema.additionalProperties === false) err(`unexpected property "${k}"`);
    }
  }
  return errors;
}
