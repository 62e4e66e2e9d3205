# command-line tool: added with the planners
