import './styles.css'
import { Shell } from './app/shell'
import { registerRouteHook } from './app/route-hook'
import { installTestHook } from './app/test-hook'
import { detectAssignment } from './scorm/detect'
import { holdFirstPaint } from './app/first-paint'

// The lecture's tour (src/tour) claims the #/tour routes, and loads with the first of them.
registerRouteHook({
  claims: (route) => route.path.split('/')[0] === 'tour',
  load: () => import('./tour/tour').then(({ createTour }) => createTour()),
})

const startShell = (): void => {
  const shell = new Shell(() =>
    import('./render/renderer').then(({ SharedRenderer }) => SharedRenderer.create()),
  )
  // Only the test build (`npm run build:test`, vite's mode `test`) has the hook; the users' build drops it.
  if (import.meta.env.MODE === 'test') installTestHook(shell)
}

// An assignment page (a SCORM package, or `assignment=` in the address) loads its walker first;
// the plain app loads nothing more.
const assignment = detectAssignment()
if (assignment) import('./scorm/boot').then(({ boot }) => boot(assignment, startShell), startShell)
else {
  holdFirstPaint()
  startShell()
}
