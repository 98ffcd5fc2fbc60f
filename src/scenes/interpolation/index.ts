import { comingSoon } from '../../app/placeholder'

export default comingSoon('interpolation')
