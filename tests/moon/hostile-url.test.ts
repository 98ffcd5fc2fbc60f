import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/moon/state'

describeHostileUrls('moon', { decode, encode, defaults, presets: PRESETS })
