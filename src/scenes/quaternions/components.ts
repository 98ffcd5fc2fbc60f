/** The size limits of a quaternion's components (parse.ts reads with them, state.ts checks the address with them). */

/** Components are limited to 10⁶ in size, so that products (≤ 4·10¹²), |q|² and inverses stay exact-ish and finite. */
export const MAX_COMPONENT = 1e6
/** …and non-zero components to at least 10⁻⁶, so that |q|² never underflows and q⁻¹ stays below 10⁶ per component. */
export const MIN_COMPONENT = 1e-6
