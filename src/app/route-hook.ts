/**
 * A guided path over the scenes, as the router (src/app/router.ts) sees it. The lecture's tour (src/tour)
 * registers here from the app's entry (src/main.ts), so src/app imports nothing from src/tour, and the tour's
 * code loads only with the first route it claims.
 *
 * Once loaded, the hook sees every route:
 * - `route(route, lang)` turns a route of its own into the scene route to show, or null for a page of its
 *   own (then `renderPage(main, lang)`); any other route it returns unchanged;
 * - `decorate(page, lang)` after a scene is mounted (the step's band above the frame).
 */
import type { Lang } from '../ui/i18n'
import type { Route } from './route'

export interface RouteHook {
  route(route: Route, lang: Lang): Route | null
  renderPage(main: HTMLElement, lang: Lang): void
  decorate(page: HTMLElement, lang: Lang): void
}

export interface RouteHookRegistration {
  /** Whether a route is the hook's own: the first such route loads it. */
  claims(route: Route): boolean
  load(): Promise<RouteHook>
}

let registration: RouteHookRegistration | null = null

export function registerRouteHook(hook: RouteHookRegistration): void {
  registration = hook
}

export function registeredRouteHook(): RouteHookRegistration | null {
  return registration
}
