malformed_xml.xml:6: malformed XML: <link> is not closed by a matching end tag
