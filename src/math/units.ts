/**
 * Degrees and radians. The math core works in radians; degrees appear only at the UI's edge (fields,
 * readouts, URL parameters), and the name of every value in degrees says so (`…Degrees`, `…Deg`).
 */

/** One degree in radians: multiply degrees by DEG to get radians, divide radians by DEG to get degrees. */
export const DEG = Math.PI / 180

export function toRadians(degrees: number): number {
  return degrees * DEG
}

export function toDegrees(radians: number): number {
  return radians / DEG
}
