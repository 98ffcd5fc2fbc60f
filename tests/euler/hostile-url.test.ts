import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/euler/state'

describeHostileUrls('euler', { decode, encode, defaults, presets: PRESETS })
