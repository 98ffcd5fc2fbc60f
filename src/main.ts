import './styles.css'
import { Shell } from './app/shell'
import { detectAssignment } from './scorm/detect'
import { holdFirstPaint } from './app/first-paint'

const startShell = (): void => {
  new Shell(() => import('./app/renderer').then(({ SharedRenderer }) => SharedRenderer.create()))
}

// An assignment page (a SCORM package, or `assignment=` in the address) loads its walker first;
// the plain app loads nothing more.
const assignment = detectAssignment()
if (assignment) import('./scorm/boot').then(({ boot }) => boot(assignment, startShell), startShell)
else {
  holdFirstPaint()
  startShell()
}
