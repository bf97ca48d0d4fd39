package org.traindyn.io;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import com.fasterxml.jackson.dataformat.yaml.YAMLMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLParser;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import org.yaml.snakeyaml.LoaderOptions;

/**
 * Reads JSON or YAML files into Jackson trees and writes trees as JSON, turning every failure into a
 * {@link DataFormatException}. Reading is bounded whatever the file (docs/formats.md): only
 * regular files are read, at most {@link #MAX_FILE_BYTES}, checked before reading and again while
 * reading; the text must be UTF-8; YAML lines are at most {@link #MAX_YAML_LINE_CHARS} long (SnakeYAML
 * takes time quadratic in the length of one token); and the parsers' own limits bound nesting depth,
 * the number of tokens and the length of names, strings and numbers.
 */
final class TreeFiles {

    /** The largest input file read, bytes (16 MiB: ten times a 100,000-section route). */
    static final long MAX_FILE_BYTES = 16L * 1024 * 1024;
    /** The longest line of a YAML file, characters (a 601-point tractive-effort table on one line has about 10,000). */
    static final int MAX_YAML_LINE_CHARS = 16_384;
    /** Deepest nesting of objects and arrays (our formats need 6; OSRD files about 8). */
    static final int MAX_NESTING_DEPTH = 64;
    /** Most tokens (values, names, brackets) of one file: a 100,000-section route has about 1.5 million. */
    static final long MAX_TOKENS = 4_000_000L;
    /** Longest number, characters (a double needs at most 24). */
    static final int MAX_NUMBER_CHARS = 100;
    /** Longest field name, characters. */
    static final int MAX_NAME_CHARS = 1_000;
    /** Longest string value, characters. */
    static final int MAX_STRING_CHARS = 100_000;

    private static final StreamReadConstraints LIMITS = StreamReadConstraints.builder()
            .maxNestingDepth(MAX_NESTING_DEPTH).maxTokenCount(MAX_TOKENS).maxNumberLength(MAX_NUMBER_CHARS)
            .maxNameLength(MAX_NAME_CHARS).maxStringLength(MAX_STRING_CHARS).maxDocumentLength(MAX_FILE_BYTES).build();

    // A key given twice would otherwise silently keep the last value, and what follows the first value
    // (a second object, a second YAML document) would be ignored.
    private static final ObjectMapper JSON = JsonMapper.builder(JsonFactory.builder().streamReadConstraints(LIMITS).build())
            .enable(SerializationFeature.INDENT_OUTPUT).enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS).build();
    // YAMLFactory's builder, unlike its constructor, leaves EMPTY_STRING_AS_NULL off: "key:" with no value is null.
    private static final ObjectMapper YAML = YAMLMapper.builder(YAMLFactory.builder().streamReadConstraints(LIMITS)
            .loaderOptions(yamlLimits()).enable(YAMLParser.Feature.EMPTY_STRING_AS_NULL).build())
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION).enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .build();

    private TreeFiles() {
    }

    private static LoaderOptions yamlLimits() {
        LoaderOptions o = new LoaderOptions();
        // SnakeYAML's own default (3 MB) would refuse files the size limit allows.
        o.setCodePointLimit((int) MAX_FILE_BYTES);
        o.setNestingDepthLimit(MAX_NESTING_DEPTH);
        return o;
    }

    /**
     * Parses a file as JSON when its content starts with '{' or '[', else as YAML (decided by the
     * content, never by the file name).
     *
     * @param file the file
     * @return the root node, never missing
     */
    static JsonNode parse(Path file) {
        String text = readText(file);
        String start = text.stripLeading();
        boolean json = start.startsWith("{") || start.startsWith("[");
        if (!json) {
            checkLineLengths(file, text);
        }
        return parse(file, text, json);
    }

    /**
     * Parses a file as JSON, whatever its content.
     *
     * @param file the file
     * @return the root node, never missing
     */
    static JsonNode parseJson(Path file) {
        return parse(file, readText(file), true);
    }

    static JsonNode parse(Path file, String text, boolean json) {
        JsonNode root;
        try {
            root = (json ? JSON : YAML).readTree(text);
        } catch (StreamConstraintsException e) {
            throw new DataFormatException(file, "", (json ? "JSON" : "YAML") + " file refused" + at(e.getLocation())
                    + ": " + limitMessage(e.getOriginalMessage()), e);
        } catch (JsonProcessingException e) {
            throw new DataFormatException(file, "", (json ? "JSON" : "YAML") + " syntax error" + at(e.getLocation())
                    + ": " + limitMessage(parserMessage(e.getOriginalMessage())), e);
        }
        if (root == null || root.isMissingNode() || root.isNull()) {
            throw new DataFormatException(file, "", "the file is empty");
        }
        return root;
    }

    /** A limit's message without the name of the Java method that sets it. */
    private static String limitMessage(String message) {
        return message == null ? "a limit is exceeded" : message.replaceAll(",? ?from `[^`]*`", "");
    }

    private static void checkLineLengths(Path file, String text) {
        int line = 1;
        int startOfLine = 0;
        for (int i = 0; i < text.length(); i++) {
            if (text.charAt(i) == '\n') {
                line++;
                startOfLine = i + 1;
            } else if (i - startOfLine >= MAX_YAML_LINE_CHARS) {
                throw new DataFormatException(file, "", "line " + line + " is longer than " + MAX_YAML_LINE_CHARS
                        + " characters, the most a YAML line may have");
            }
        }
    }

    /**
     * Reads a whole regular file of at most {@link #MAX_FILE_BYTES} as UTF-8 text, without a leading
     * byte-order mark; never reads more than the limit, whatever the file.
     */
    static String readText(Path file) {
        BasicFileAttributes attributes;
        try {
            attributes = Files.readAttributes(file, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            throw new DataFormatException(file, "", "cannot read the file: it does not exist", e);
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + reason(e), e);
        }
        if (attributes.isDirectory()) {
            throw new DataFormatException(file, "", "cannot read the file: it is a directory");
        }
        if (!attributes.isRegularFile()) {
            // A FIFO would block until a writer comes, a device such as /dev/zero never ends.
            throw new DataFormatException(file, "", "cannot read the file: it is not a regular file (a device, FIFO or"
                    + " socket); give a file");
        }
        if (attributes.size() > MAX_FILE_BYTES) {
            throw tooLarge(file, attributes.size());
        }
        byte[] bytes;
        try (InputStream in = Files.newInputStream(file)) {
            // One byte more than allowed tells a file that grew since its size was read.
            bytes = in.readNBytes((int) MAX_FILE_BYTES + 1);
        } catch (AccessDeniedException e) {
            throw new DataFormatException(file, "", "cannot read the file: access denied", e);
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + reason(e), e);
        }
        if (bytes.length > MAX_FILE_BYTES) {
            throw tooLarge(file, bytes.length);
        }
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new DataFormatException(file, "", "the file is not UTF-8 text", e);
        }
        return text.startsWith("\uFEFF") ? text.substring(1) : text; // a byte-order mark left by some editors
    }

    private static DataFormatException tooLarge(Path file, long bytes) {
        return new DataFormatException(file, "", "the file has " + (bytes > MAX_FILE_BYTES ? "more than " : "") + MAX_FILE_BYTES
                + " bytes (16 MiB), the most a data file may have");
    }

    /**
     * The parser's reason without what repeats the location: SnakeYAML's "in 'reader', line, column"
     * lines with their source snippet and caret, Jackson's "[Source: ...]" notes.
     */
    static String parserMessage(String message) {
        if (message == null) {
            return "unreadable content";
        }
        StringBuilder out = new StringBuilder();
        String[] lines = message.split("\\R");
        for (int i = 0; i < lines.length; i++) {
            String line = lines[i].trim();
            if (line.startsWith("in 'reader'")) {
                i++; // the snippet line that follows; the caret line is dropped below
                continue;
            }
            if (line.isEmpty() || line.matches("\\^+")) {
                continue;
            }
            out.append(out.length() == 0 ? "" : ", ").append(line);
        }
        return out.toString().replaceAll("\\[Source: [^\\]]*?line: (\\d+), column: (\\d+)\\]", "line $1, column $2");
    }

    private static String reason(IOException e) {
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    private static String at(JsonLocation loc) {
        return loc == null || loc.getLineNr() < 0 ? "" : " at line " + loc.getLineNr() + ", column " + loc.getColumnNr();
    }

    /** @return a new empty JSON object */
    static ObjectNode newObject() {
        return JSON.createObjectNode();
    }

    /**
     * Writes a tree as indented JSON.
     *
     * @param root the tree
     * @param file the file, replaced if it exists
     */
    static void write(JsonNode root, Path file) {
        try {
            Path parent = file.toAbsolutePath().getParent();
            if (parent != null) {
                Files.createDirectories(parent);
            }
            Files.write(file, (JSON.writeValueAsString(root) + System.lineSeparator())
                    .getBytes(StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot write the file: " + reason(e), e);
        }
    }
}
