package org.traindyn.io;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.dataformat.yaml.YAMLMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/** Reads JSON or YAML files into Jackson trees and writes trees as JSON, turning every failure into a {@link DataFormatException}. */
final class TreeFiles {

    // A key given twice would otherwise silently keep the last value.
    private static final ObjectMapper JSON = JsonMapper.builder().enable(SerializationFeature.INDENT_OUTPUT)
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION).build();
    private static final ObjectMapper YAML = YAMLMapper.builder()
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION).build();

    private TreeFiles() {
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
        if (text.startsWith("\uFEFF")) {
            text = text.substring(1); // a byte-order mark left by some editors
        }
        String start = text.stripLeading();
        boolean json = start.startsWith("{") || start.startsWith("[");
        JsonNode root;
        try {
            root = (json ? JSON : YAML).readTree(text);
        } catch (JsonProcessingException e) {
            throw new DataFormatException(file, "", (json ? "JSON" : "YAML") + " syntax error" + at(e.getLocation())
                    + ": " + parserMessage(e.getOriginalMessage()), e);
        }
        if (root == null || root.isMissingNode() || root.isNull()) {
            throw new DataFormatException(file, "", "the file is empty");
        }
        return root;
    }

    private static String readText(Path file) {
        if (Files.isDirectory(file)) {
            throw new DataFormatException(file, "", "cannot read the file: it is a directory");
        }
        try {
            return new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new DataFormatException(file, "", "cannot read the file: it does not exist", e);
        } catch (AccessDeniedException e) {
            throw new DataFormatException(file, "", "cannot read the file: access denied", e);
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + reason(e), e);
        }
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
