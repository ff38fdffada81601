/**
 * JMH benchmarks of envrep and the generated maps they run on. Run with
 * {@code java -jar envrep-bench/target/benchmarks.jar}.
 */
package io.envrep.bench;
