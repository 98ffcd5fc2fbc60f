/** Languages live in the ui layer (src/ui/i18n.ts), below the app; scenes and the build may keep importing them from here. */
export * from '../ui/i18n'
