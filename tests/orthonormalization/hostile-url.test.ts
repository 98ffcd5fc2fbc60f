import { describeHostileUrls } from '../hostile-url'
import { PRESETS, defaults, decode, encode } from '../../src/scenes/orthonormalization/state'

describeHostileUrls('orthonormalization', { decode, encode, defaults, presets: PRESETS })
