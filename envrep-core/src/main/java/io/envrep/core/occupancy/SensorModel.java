package io.envrep.core.occupancy;

/**
 * An inverse sensor model in probabilities, with its log-odds (computed in float, as OctoMap does):
 * {@code logOdds(p) = (float) log(p / (1 - p))}.
 *
 * @param hitProbability  P(occupied | hit), in (0.5, 1)
 * @param missProbability P(occupied | miss), in (0, 0.5)
 * @param clampMin        the lowest probability a cell can reach, in (0, 0.5]
 * @param clampMax        the highest probability a cell can reach, in [0.5, 1)
 */
public record SensorModel(double hitProbability, double missProbability, double clampMin, double clampMax) {

    /** OctoMap's defaults: hit 0.7, miss 0.4, clamping 0.1192 / 0.971. */
    public static final SensorModel OCTOMAP = new SensorModel(0.7, 0.4, 0.1192, 0.971);

    /**
     * Validates the model.
     *
     * @param hitProbability  the component of the same name
     * @param missProbability the component of the same name
     * @param clampMin        the component of the same name
     * @param clampMax        the component of the same name
     * @throws IllegalArgumentException if a probability is outside its range
     */
    public SensorModel {
        if (!(hitProbability > 0.5 && hitProbability < 1)) {
            throw new IllegalArgumentException("hit probability must be in (0.5, 1), got " + hitProbability);
        }
        if (!(missProbability > 0 && missProbability < 0.5)) {
            throw new IllegalArgumentException("miss probability must be in (0, 0.5), got " + missProbability);
        }
        if (!(clampMin > 0 && clampMin <= 0.5)) {
            throw new IllegalArgumentException("clamp min must be in (0, 0.5], got " + clampMin);
        }
        if (!(clampMax >= 0.5 && clampMax < 1)) {
            throw new IllegalArgumentException("clamp max must be in [0.5, 1), got " + clampMax);
        }
    }

    /**
     * The log-odds of a probability, in float as OctoMap computes it.
     *
     * @param p a probability in (0, 1)
     * @return {@code (float) log(p / (1 - p))}
     */
    public static float logOdds(double p) {
        return (float) Math.log(p / (1 - p));
    }

    /**
     * The probability of a log-odds value: {@code 1 - 1 / (1 + exp(l))}.
     *
     * @param logOdds a log-odds value
     * @return the probability
     */
    public static double probability(double logOdds) {
        return 1 - 1 / (1 + Math.exp(logOdds));
    }

    /**
     * The log-odds increment of a hit.
     *
     * @return {@code logOdds(hitProbability)}
     */
    public float hitLogOdds() {
        return logOdds(hitProbability);
    }

    /**
     * The log-odds increment of a miss.
     *
     * @return {@code logOdds(missProbability)} (negative)
     */
    public float missLogOdds() {
        return logOdds(missProbability);
    }

    /**
     * The lower clamp in log-odds.
     *
     * @return {@code logOdds(clampMin)}
     */
    public float minLogOdds() {
        return logOdds(clampMin);
    }

    /**
     * The upper clamp in log-odds.
     *
     * @return {@code logOdds(clampMax)}
     */
    public float maxLogOdds() {
        return logOdds(clampMax);
    }
}
