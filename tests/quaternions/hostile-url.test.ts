import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/quaternions/state'

describeHostileUrls('quaternions', { decode, encode, defaults, presets: PRESETS })
