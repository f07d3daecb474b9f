<?xml version="1.0" encoding="UTF-8"?>
<!-- The walk log of docs/spec/log-format.md section 1: its first line is
     "# footnav log v1" (after an optional UTF-8 byte-order mark). Files named
     *.fnlog are walk logs by name; a .csv is one when it starts with the magic,
     so a double-click on a recorded walk opens footnav while other CSV files
     keep their spreadsheet. The *.csv glob, weaker than text/csv's (weight 50),
     makes the name ambiguous, so GLib and Qt read the magic: measured with
     gio info and QMimeDatabase (Qt 6.4) on one database built by
     update-mime-database, a walk log .csv is text/x-footnav-log and any other
     .csv stays text/csv. Without it both stop at the name (text/csv). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-footnav-log">
    <comment>footnav walk log</comment>
    <sub-class-of type="text/csv"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.fnlog"/>
    <glob pattern="*.csv" weight="30"/>
    <magic priority="80">
      <match type="string" offset="0" value="# footnav log v1"/>
      <match type="string" offset="0" value="\xef\xbb\xbf# footnav log v1"/>
    </magic>
  </mime-type>
  <!-- The raw-byte capture of docs/link.md ("Raw capture"): magic "FNRAW1\n\0". -->
  <mime-type type="application/x-footnav-raw">
    <comment>footnav raw serial capture</comment>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.fnraw"/>
    <magic priority="80">
      <match type="string" offset="0" value="FNRAW1\n\0"/>
    </magic>
  </mime-type>
</mime-info>
