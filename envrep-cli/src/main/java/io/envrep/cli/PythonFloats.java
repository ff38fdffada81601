package io.envrep.cli;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;

/**
 * Formats doubles as Python's {@code repr(float)} does: the shortest decimal that reads back as the same double,
 * the closest one when several are as short; plain notation with at least one decimal for 1e-4 <= |x| < 1e16,
 * scientific ({@code 5e-05}) otherwise. Java 17's {@code Double.toString} is not always the shortest.
 */
final class PythonFloats {

    private PythonFloats() {
    }

    static String repr(double x) {
        if (Double.isNaN(x)) {
            return "nan";
        }
        if (Double.isInfinite(x)) {
            return x > 0 ? "inf" : "-inf";
        }
        if (x == 0) {
            return 1 / x < 0 ? "-0.0" : "0.0";
        }
        BigDecimal exact = new BigDecimal(x);
        BigDecimal shortest = exact;
        for (int digits = 1; digits <= 17; digits++) {
            BigDecimal candidate = exact.round(new MathContext(digits, RoundingMode.HALF_EVEN));
            if (candidate.doubleValue() == x) {
                shortest = candidate;
                break;
            }
        }
        shortest = shortest.stripTrailingZeros();
        double abs = Math.abs(x);
        if (abs >= 1e-4 && abs < 1e16) {
            String s = shortest.toPlainString();
            return s.contains(".") ? s : s + ".0";
        }
        // Scientific, as Python: mantissa digits, 'e', sign, at least two exponent digits.
        String digits = shortest.unscaledValue().abs().toString();
        int exponent = digits.length() - 1 - shortest.scale();
        String mantissa = digits.length() == 1 ? digits : digits.charAt(0) + "." + digits.substring(1);
        String sign = x < 0 ? "-" : "";
        String expSign = exponent < 0 ? "-" : "+";
        String expDigits = String.valueOf(Math.abs(exponent));
        if (expDigits.length() < 2) {
            expDigits = "0" + expDigits;
        }
        return sign + mantissa + "e" + expSign + expDigits;
    }
}
