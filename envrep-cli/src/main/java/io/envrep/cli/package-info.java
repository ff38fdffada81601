/**
 * The {@code envrep} command line (picocli): one class per command, the shared error and output handling.
 */
package io.envrep.cli;
