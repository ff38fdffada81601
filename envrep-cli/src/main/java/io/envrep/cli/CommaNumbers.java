package io.envrep.cli;

/** Parses option values of comma-separated numbers such as {@code x,y} or {@code minx,miny,maxx,maxy}. */
final class CommaNumbers {

    private CommaNumbers() {
    }

    /**
     * The numbers of a value, or null unless it is exactly {@code count} finite numbers separated by commas
     * (spaces around them allowed); callers report the option and what they expected.
     */
    static double[] parse(String text, int count) {
        String[] parts = text.split(",", -1);
        if (parts.length != count) {
            return null;
        }
        double[] v = new double[count];
        for (int i = 0; i < count; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                return null;
            }
            if (!Double.isFinite(v[i])) {
                return null;
            }
        }
        return v;
    }
}
