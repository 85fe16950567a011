package org.uavta.packaging;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.xml.parsers.DocumentBuilderFactory;

import org.w3c.dom.Element;
import org.w3c.dom.Node;

/** Reading the build's pom.xml files in the packaging tests. */
final class Pom {

    private Pom() {
    }

    /** The project element of {@code modules/MODULE/pom.xml}. */
    static Element module(String module) throws Exception {
        return DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(Path.of("modules", module, "pom.xml").toFile())
                .getDocumentElement();
    }

    /** The element reached by the tags in turn (the first of each), or null. */
    static Element child(Element e, String... tags) {
        Element at = e;
        for (String tag : tags) {
            List<Element> c = children(at, tag);
            if (c.isEmpty()) {
                return null;
            }
            at = c.get(0);
        }
        return at;
    }

    /** The child elements of {@code e} (none for null) named {@code tag}. */
    static List<Element> children(Element e, String tag) {
        List<Element> out = new ArrayList<>();
        if (e != null) {
            for (Node n = e.getFirstChild(); n != null; n = n.getNextSibling()) {
                if (n instanceof Element c && c.getTagName().equals(tag)) {
                    out.add(c);
                }
            }
        }
        return out;
    }

    /** The text of {@code e}'s child {@code tag}, or {@code otherwise} when it has none. */
    static String text(Element e, String tag, String otherwise) {
        Element c = child(e, tag);
        return c == null ? otherwise : c.getTextContent().trim();
    }
}
