package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.traindyn.physics.PhysicalRange;

/**
 * A node of a parsed file together with its path inside the file ({@code vehicles[2].mass}), so
 * that every error can name the file and the field. Typed getters refuse wrong types.
 */
final class Node {

    private final Path file;
    private final JsonNode value;
    private final String path;

    private Node(Path file, JsonNode value, String path) {
        this.file = file;
        this.value = value;
        this.path = path;
    }

    /**
     * @param file the file the tree was read from
     * @param root the root node
     * @return the root, with an empty path
     */
    static Node root(Path file, JsonNode root) {
        return new Node(file, root, "");
    }

    /** @return the path of this node inside the file */
    String path() {
        return path;
    }

    /** @return the file */
    Path file() {
        return file;
    }

    /**
     * @param reason what is wrong with this node
     * @return an exception naming the file, this node's path and the reason
     */
    DataFormatException error(String reason) {
        return new DataFormatException(file, path, reason);
    }

    /**
     * @param format a {@link String#format} pattern for the reason
     * @param args its arguments
     * @return an exception naming the file, this node's path and the reason
     */
    DataFormatException error(String format, Object... args) {
        return error(String.format(Locale.ROOT, format, args));
    }

    /**
     * Runs a model constructor, re-throwing its argument errors with this node's file and path.
     *
     * @param build the constructor call
     * @param <T> what it builds
     * @return what it built
     */
    <T> T build(Supplier<T> build) {
        try {
            return build.get();
        } catch (IllegalArgumentException e) {
            throw new DataFormatException(file, path, e.getMessage(), e);
        }
    }

    /** @return this node, refused unless it is an object */
    Node object() {
        if (!value.isObject()) {
            throw error("expected an object, found " + describe(value));
        }
        return this;
    }

    /**
     * @param name a field name
     * @return whether this object has the field with a non-null value
     */
    boolean has(String name) {
        JsonNode v = object().value.get(name);
        return v != null && !v.isNull();
    }

    /**
     * @param name a field name
     * @return the field, refused when absent or null
     */
    Node get(String name) {
        if (!has(name)) {
            throw new DataFormatException(file, child(name), "required field is missing");
        }
        return new Node(file, value.get(name), child(name));
    }

    /**
     * @param name a field name
     * @return the field, or null when absent or null
     */
    Node opt(String name) {
        return has(name) ? get(name) : null;
    }

    private String child(String name) {
        return path.isEmpty() ? name : path + "." + name;
    }

    /** @return the elements of this array, refused unless it is an array */
    List<Node> elements() {
        if (!value.isArray()) {
            throw error("expected an array, found " + describe(value));
        }
        List<Node> out = new ArrayList<>();
        for (int i = 0; i < value.size(); i++) {
            out.add(new Node(file, value.get(i), path + "[" + i + "]"));
        }
        return out;
    }

    /**
     * @param size the required number of elements
     * @return the elements of this array, refused unless it has exactly that many
     */
    List<Node> tuple(int size) {
        List<Node> out = elements();
        if (out.size() != size) {
            throw error("expected an array of %d elements, found %d", size, out.size());
        }
        return out;
    }

    /**
     * @param min the smallest number of elements allowed
     * @return the elements of this array, refused when it has fewer
     */
    List<Node> elements(int min) {
        List<Node> out = elements();
        if (out.size() < min) {
            throw error("expected at least %d element%s, found %d", min, min == 1 ? "" : "s", out.size());
        }
        return out;
    }

    /**
     * @param min the smallest number of elements allowed
     * @param max the largest number of elements allowed (checked before any element is looked at)
     * @return the elements of this array, refused when it has fewer or more
     */
    List<Node> elements(int min, int max) {
        if (value.isArray() && value.size() > max) {
            throw error("expected at most %d elements, found %d", max, value.size());
        }
        return elements(min);
    }

    /** @return this node's number, refused unless it is a finite number */
    double number() {
        if (!value.isNumber()) {
            throw error("expected a number, found " + describe(value));
        }
        double d = value.doubleValue();
        if (!Double.isFinite(d)) {
            throw error("expected a finite number, found " + value.asText());
        }
        return d;
    }

    /** @return this node's number, refused unless it is > 0 */
    double positive() {
        double d = number();
        if (!(d > 0.0)) {
            throw error("must be > 0, was " + d);
        }
        return d;
    }

    /** @return this node's number, refused when negative */
    double notNegative() {
        double d = number();
        if (d < 0.0) {
            throw error("must be >= 0, was " + d);
        }
        return d;
    }

    /**
     * @param min the smallest value allowed
     * @return this node's number, refused when below min
     */
    double atLeast(double min) {
        double d = number();
        if (d < min) {
            throw error("must be >= " + min + ", was " + d);
        }
        return d;
    }

    /**
     * @param range the range of physical sense, in its own unit, which the file's unit is too
     * @return this node's number, refused outside the range with a message that gives the range
     */
    double within(PhysicalRange range) {
        return within(range, 1.0, range.unit());
    }

    /**
     * @param range the range of physical sense, in its own unit
     * @param rangeUnitsPerFileUnit how many of the range's units one unit of the file is (1000 for t against kg)
     * @param fileUnit the unit of the file's value, for the message
     * @return this node's number in the file's unit, refused outside the range
     */
    double within(PhysicalRange range, double rangeUnitsPerFileUnit, String fileUnit) {
        double d = number();
        if (!range.contains(d * rangeUnitsPerFileUnit)) {
            throw error(range.refusal(d, rangeUnitsPerFileUnit, fileUnit));
        }
        return d;
    }

    /** @return this node's string, refused unless it is a string */
    String text() {
        if (!value.isTextual()) {
            throw error("expected a string, found " + describe(value));
        }
        return value.textValue();
    }

    /** @return this node's boolean, refused unless it is true or false */
    boolean bool() {
        if (!value.isBoolean()) {
            throw error("expected true or false, found " + describe(value));
        }
        return value.booleanValue();
    }

    /**
     * @param allowed the allowed strings
     * @return this node's string, refused unless it is one of the allowed
     */
    String oneOf(String... allowed) {
        String s = text();
        if (!Arrays.asList(allowed).contains(s)) {
            throw error("expected one of %s, found \"%s\"", String.join(", ", quoted(allowed)), s);
        }
        return s;
    }

    /**
     * Refuses fields other than the listed ones (our own formats only: a misspelt optional field
     * would otherwise be silently ignored).
     *
     * @param known the field names this object may have
     */
    void allowOnly(String... known) {
        List<String> names = Arrays.asList(known);
        Iterator<String> it = object().value.fieldNames();
        while (it.hasNext()) {
            String name = it.next();
            if (!names.contains(name)) {
                throw new DataFormatException(file, child(name), "unknown field (allowed here: "
                        + String.join(", ", names) + ")");
            }
        }
    }

    /**
     * Like {@link #allowOnly}, for use in a chain.
     *
     * @param known the field names this object may have
     * @return this node
     */
    Node allowing(String... known) {
        allowOnly(known);
        return this;
    }

    /** @return the field names of this object, in file order */
    Iterator<String> fieldNames() {
        return object().value.fieldNames();
    }

    /** @return the number or string value as text, for messages */
    String raw() {
        return value.isTextual() ? value.textValue() : value.toString();
    }

    private static List<String> quoted(String[] values) {
        List<String> out = new ArrayList<>();
        for (String v : values) {
            out.add("\"" + v + "\"");
        }
        return out;
    }

    static String describe(JsonNode v) {
        if (v.isTextual()) {
            String s = v.textValue();
            return "the string \"" + (s.length() > 40 ? s.substring(0, 40) + "..." : s) + "\"";
        }
        if (v.isNumber()) {
            return "the number " + v.asText();
        }
        if (v.isBoolean()) {
            return "the boolean " + v.asText();
        }
        if (v.isArray()) {
            return "an array";
        }
        if (v.isObject()) {
            return "an object";
        }
        return v.isNull() ? "null" : "a " + v.getNodeType().toString().toLowerCase(Locale.ROOT);
    }
}
