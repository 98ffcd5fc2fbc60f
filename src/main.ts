import './styles.css'
import { Shell } from './app/shell'

new Shell(() => import('./app/renderer').then(({ SharedRenderer }) => SharedRenderer.create()))
