empty_file.xml: malformed XML: the document is empty
