/**
 * The slides' pseudocode of each method (DIGEST §1), with which lines run between one recorded frame and the next
 * (the scene highlights them in turn when it steps). Pure: strings and line numbers only.
 */
import type { MethodId } from './settings'

export interface Pseudocode {
  lines: string[]
  /** The line "record a frame of the animation": where each method rests between frames. */
  record: number
  /** The lines executed from one recorded frame to the next, ending at `record`. */
  sequence: number[]
}

const RECORD = '    record a frame of the animation'

/** `stepText` is the step as shown (e.g. "5"); `repairLine` the app's extra line when a repair is on. */
export function pseudocode(method: MethodId, stepText: string, repairLine: string | null): Pseudocode {
  const repair = repairLine === null ? [] : [`    ${repairLine}`]
  switch (method) {
    case 'a': {
      const lines = [
        'for each point P of the moon { P\u2032 = P }',
        `Rdy = y-axis rotation of ${stepText} degrees`,
        'repeat until (done) {',
        '    for each point P\u2032 of the moon { P\u2032 = Rdy*P\u2032 }',
        ...repair,
        RECORD,
        '}',
      ]
      const record = lines.indexOf(RECORD)
      return { lines, record, sequence: repair.length ? [3, 4, record] : [3, record] }
    }
    case 'b':
    case 'd': {
      const gl = method === 'd'
      const lines = [
        gl ? 'R = mat3.create()            // Float32Array' : 'R = identity matrix',
        gl
          ? `Rdy = ${stepText}\u00b0 y-rotation in a Float32Array`
          : `Rdy = y-axis rotation of ${stepText} degrees`,
        'repeat until (done) {',
        gl
          ? '    for each P: vec3.transformMat3(P\u2032, P, R)'
          : '    for each point P of the moon { P\u2032 = R*P }',
        RECORD,
        gl ? '    mat3.multiply(R, R, Rdy)' : '    R = R*Rdy',
        ...repair,
        '}',
      ]
      return { lines, record: 4, sequence: repair.length ? [5, 6, 3, 4] : [5, 3, 4] }
    }
    case 'c': {
      const lines = [
        'y = 0',
        'repeat until (done) {',
        "    R = y-axis rotation matrix of 'y' degrees",
        '    for each point P of the moon { P\u2032 = R*P }',
        RECORD,
        `    y = y+${stepText}       // here: y = n\u00b7${stepText}, n an integer`,
        '}',
      ]
      return { lines, record: 4, sequence: [5, 2, 3, 4] }
    }
  }
}
