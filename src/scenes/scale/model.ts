/**
 * The scale scene's logic (lecture, "Problemy skalowania"), without three.js or DOM.
 *
 * A flight-simulator database stores world coordinates in float32 vertex buffers. Far from the world origin the
 * float32 grid is coarse — 6.25 cm at 1000 km, 1 m at 10 000 km (DIGEST.md §3) — and every vertex snaps to it.
 * The remedy is a local data set with its own origin: vertices relative to the airport's origin (small numbers,
 * fine grid), the origin offset applied in float64 on the CPU (three.js computes model-view matrices in float64).
 *
 * `vertexError` emulates what the GPU computes: a float32 vertex times the float32 model-view matrix, with every
 * product and sum rounded to float32 (GLSL highp), against the exact eye-space position computed in float64.
 */
import { precision } from '../../math'
import { groupDigits } from '../../ui/i18n'

/** The slider's range: 1 m … 10 000 km (lecture: "an area measured in thousands of kilometres"). */
export const MIN_DISTANCE = 1
export const MAX_DISTANCE = 1e7

/** D = 10^t metres for the log slider's t ∈ [0, 7]. */
export function distanceFromSlider(t: number): number {
  return 10 ** Math.min(Math.log10(MAX_DISTANCE), Math.max(0, t))
}

export function sliderFromDistance(distance: number): number {
  return Math.log10(Math.min(MAX_DISTANCE, Math.max(MIN_DISTANCE, distance)))
}

/** The gap between neighbouring float32 numbers at x (precision.spacing with 23 mantissa bits). */
export function float32Spacing(x: number): number {
  return precision.spacing(x, precision.FLOAT32_BITS)
}

/**
 * Fills a vertex buffer from the local (airport-relative) coordinates: world coordinates origin + local (the fault:
 * a Float32Array rounds each to the float32 grid at |origin|), or the local coordinates themselves (the remedy).
 */
export function writeVertexBuffer(
  out: Float32Array,
  local: ArrayLike<number>,
  origin: ArrayLike<number>,
  localOrigin: boolean,
): Float32Array {
  const ox = localOrigin ? 0 : origin[0]
  const oy = localOrigin ? 0 : origin[1]
  const oz = localOrigin ? 0 : origin[2]
  for (let i = 0; i < local.length; i += 3) {
    out[i] = ox + local[i]
    out[i + 1] = oy + local[i + 1]
    out[i + 2] = oz + local[i + 2]
  }
  return out
}

const f = Math.fround
const _mv = new Float64Array(16)

/**
 * The largest distance (metres) between where the GPU puts a vertex in eye space and where it belongs.
 * - `buffer`: the vertex buffer as uploaded (float32; world or local coordinates);
 * - `local`: the same vertices relative to `origin`, exactly;
 * - `modelView`: the model-view matrix three.js computed in float64 (column-major, as Matrix4.elements); it is
 *   uploaded as float32, so it is rounded here first;
 * - `view`: the camera's view matrix (camera.matrixWorldInverse, float64, column-major), for the exact reference
 *   view · (origin + local), also in float64.
 * Allocation-free.
 */
export function vertexError(
  buffer: ArrayLike<number>,
  local: ArrayLike<number>,
  origin: ArrayLike<number>,
  modelView: ArrayLike<number>,
  view: ArrayLike<number>,
): number {
  for (let i = 0; i < 16; i++) _mv[i] = f(modelView[i])
  const m = _mv
  let worst = 0
  for (let i = 0; i < buffer.length; i += 3) {
    const x = f(buffer[i]),
      y = f(buffer[i + 1]),
      z = f(buffer[i + 2])
    // GPU: eye = MV · (x, y, z, 1) in float32, each operation rounded (no fused multiply-add assumed).
    const ex = f(f(f(f(m[0] * x) + f(m[4] * y)) + f(m[8] * z)) + m[12])
    const ey = f(f(f(f(m[1] * x) + f(m[5] * y)) + f(m[9] * z)) + m[13])
    const ez = f(f(f(f(m[2] * x) + f(m[6] * y)) + f(m[10] * z)) + m[14])
    // Exact: view · (origin + local) in float64.
    const wx = origin[0] + local[i],
      wy = origin[1] + local[i + 1],
      wz = origin[2] + local[i + 2]
    const rx = view[0] * wx + view[4] * wy + view[8] * wz + view[12]
    const ry = view[1] * wx + view[5] * wy + view[9] * wz + view[13]
    const rz = view[2] * wx + view[6] * wy + view[10] * wz + view[14]
    const d = Math.hypot(ex - rx, ey - ry, ez - rz)
    if (d > worst) worst = d
  }
  return worst
}

/** The largest |coordinate| in a buffer: what the float32 numbers in it have to hold. */
export function largestCoordinate(buffer: ArrayLike<number>): number {
  let largest = 0
  for (let i = 0; i < buffer.length; i++) largest = Math.max(largest, Math.abs(buffer[i]))
  return largest
}

const UNITS: readonly { unit: string; metres: number }[] = [
  { unit: 'km', metres: 1000 },
  { unit: 'm', metres: 1 },
  { unit: 'cm', metres: 0.01 },
  { unit: 'mm', metres: 0.001 },
  { unit: 'µm', metres: 1e-6 },
  { unit: 'nm', metres: 1e-9 },
]

/**
 * A length for people: the largest unit (km, m, cm, mm, µm, nm) in which it is at least 1, with up to `significant`
 * significant digits and no trailing zeros; a decimal comma in Polish; digits grouped from five on (groupDigits):
 * "1000 km", "10 000 km", "6.25 cm", "1 m", "0 m".
 */
export function formatLength(
  metres: number,
  lang: 'pl' | 'en',
  significant = 3,
  /** 'trim' drops trailing zeros (exact lengths: "1 m", "6.25 cm"); 'keep' shows every significant digit, so that
   * a measured value that moves (the drifting camera's error) always reads with the same digits: "7.0 cm", "6.6 cm". */
  zeros: 'trim' | 'keep' = 'trim',
): string {
  if (Number.isNaN(metres)) return '—'
  if (!Number.isFinite(metres)) return '∞'
  if (metres === 0) return '0 m'
  const magnitude = Math.abs(metres)
  const { unit, metres: size } =
    UNITS.find((u) => magnitude >= u.metres * (1 - 1e-12)) ?? UNITS[UNITS.length - 1]
  const value = metres / size
  const digits = Math.max(0, significant - 1 - Math.floor(Math.log10(Math.abs(value))))
  let text = value.toFixed(digits)
  if (zeros === 'trim' && text.includes('.')) text = text.replace(/0+$/, '').replace(/\.$/, '')
  text = groupDigits(text.replace('-', ''))
  if (value < 0) text = `−${text}`
  if (lang === 'pl') text = text.replace('.', ',')
  return `${text} ${unit}`
}
