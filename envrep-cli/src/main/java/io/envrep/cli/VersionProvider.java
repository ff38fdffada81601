package io.envrep.cli;

import picocli.CommandLine.IVersionProvider;

/**
 * Reports the version from the jar manifest (the Maven project version), or "development" when run from classes.
 */
final class VersionProvider implements IVersionProvider {
    @Override
    public String[] getVersion() {
        String v = Main.class.getPackage().getImplementationVersion();
        return new String[] {"envrep " + (v == null ? "development build" : v)};
    }
}
