/**
 * Unexported kernels. They assume valid input: the public facades validate once and call in here.
 */
package io.envrep.core.internal;
